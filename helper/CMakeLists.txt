# The GPL side of kouxing, a folder of its own so that the licence boundary is a folder boundary:
# nothing here is linked into kouxing's libraries or programs, which start the helper as a
# separate process (speech/voice.cpp) and read its output (speech/speech.h).
find_package(PkgConfig REQUIRED)
# kouxing-speak: the speech helper, linked with libespeak-ng (GPL-3.0-or-later, so this program
# is distributed under the GPL; kouxing only starts it as a process). Built when Debian's
# libespeak-ng-dev is there; without it `say` makes silent videos.
pkg_check_modules(ESPEAK_NG IMPORTED_TARGET espeak-ng)
if(ESPEAK_NG_FOUND)
  add_executable(kouxing-speak kouxing_speak.cpp)
  target_link_libraries(kouxing-speak PRIVATE PkgConfig::ESPEAK_NG kouxing_warnings)
  set_target_properties(kouxing-speak PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
else()
  message(STATUS "libespeak-ng-dev not found: no speech helper, say writes silent videos")
endif()
