# kouxing_media: the edge that writes files. Outputs that appear whole or not at all (output.h),
# MP4 through the ffmpeg program (video_writer.h), WAV and a speaker's recording through libsndfile
# (audio_file.h), and the sinks a performance is played into (sink.h).
# libsndfile (Debian's libsndfile1-dev) rather than a hand-written WAV writer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
add_library(kouxing_media STATIC output.cpp video_writer.cpp audio_file.cpp sink.cpp)
target_link_libraries(kouxing_media PUBLIC kouxing_render kouxing_speech
  PRIVATE kouxing_recording PkgConfig::SNDFILE kouxing_warnings)
