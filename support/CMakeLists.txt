# kouxing_support: what every edge shares (bounded file reading) and the header-only YAML checks.
add_library(kouxing_support STATIC files.cpp)
target_include_directories(kouxing_support PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(kouxing_support PRIVATE kouxing_warnings)
