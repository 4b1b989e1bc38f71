add_library(kouxing_coart STATIC sampling.cpp blend.cpp plot.cpp rhythm.cpp)
target_link_libraries(kouxing_coart PUBLIC kouxing_visemes PRIVATE kouxing_support kouxing_warnings)
