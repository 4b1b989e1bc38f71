# kouxing_alive: blinks, gaze, head motion and brows for a spoken sentence (the controls after
# speech in the Controls schema), from its phones, curves and voice, and the alive table.
add_library(kouxing_alive STATIC table_yaml.cpp prosody.cpp animate.cpp)
# yaml-cpp only in table_yaml.cpp, the table's loader
target_link_libraries(kouxing_alive PUBLIC kouxing_coart kouxing_frontend kouxing_controls PRIVATE yaml-cpp kouxing_support kouxing_warnings)
