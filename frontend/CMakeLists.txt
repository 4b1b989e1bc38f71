add_library(kouxing_frontend STATIC
  syllable.cpp phones.cpp lexicon.cpp text.cpp analyse.cpp sandhi.cpp
  durations.cpp durations_yaml.cpp track_io.cpp)
target_include_directories(kouxing_frontend PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kouxing_frontend PUBLIC ICU::i18n ICU::uc PRIVATE yaml-cpp kouxing_warnings)
