# OpenCC (libopencc-dev): traditional → simplified by phrase and character; it beat ICU's
# Hant-Hans transliterator on the same text (bench/hant-hans), so the frontend and the lexicon
# builder both use it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENCC REQUIRED IMPORTED_TARGET opencc)

add_library(kouxing_frontend STATIC
  syllable.cpp phones.cpp lexicon.cpp text.cpp analyse.cpp sandhi.cpp simplify.cpp
  durations.cpp durations_yaml.cpp track_io.cpp)
target_include_directories(kouxing_frontend PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(kouxing_frontend PUBLIC ICU::i18n ICU::uc PRIVATE kouxing_support yaml-cpp PkgConfig::OPENCC kouxing_warnings)
