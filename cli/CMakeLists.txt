# Audio files (the speech alone out; a speaker's recording in through kouxing_recording):
# libsndfile, Debian's, rather than a hand-written WAV writer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
add_executable(kouxing main.cpp common.cpp output.cpp check.cpp say.cpp calibrate.cpp keyframes.cpp video_writer.cpp
  audio_file.cpp)
target_link_libraries(kouxing PRIVATE kouxing_frontend kouxing_visemes kouxing_coart kouxing_muscle kouxing_gltf kouxing_render
  kouxing_speech kouxing_voice kouxing_recording PkgConfig::SNDFILE kouxing_warnings)
add_dependencies(kouxing kouxing_data)
set_target_properties(kouxing PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(TARGET kouxing-speak)
  add_dependencies(kouxing kouxing-speak)  # the voice of `say`, a separate (GPL) program
endif()
