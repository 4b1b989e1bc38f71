add_library(kouxing_visemes STATIC viseme_class.cpp assign.cpp table_yaml.cpp standards.cpp)
# yaml-cpp only in table_yaml.cpp, the table loader
target_link_libraries(kouxing_visemes PUBLIC kouxing_frontend kouxing_controls PRIVATE yaml-cpp kouxing_warnings)
