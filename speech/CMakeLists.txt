# kouxing_speech: the helper's output parsed, aligned to the script and phone tracks retimed to
# it (Apache-2.0, no espeak-ng code).
# FFTW (Debian's libfftw3-dev) for the spectra of the MFCCs that warp a recording onto the
# voice's reading (warp.cpp): a well-kept FFT rather than a hand-written one.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
add_library(kouxing_speech STATIC speech.cpp align.cpp warp.cpp)
target_link_libraries(kouxing_speech PUBLIC kouxing_frontend PRIVATE PkgConfig::FFTW3F kouxing_warnings)

# kouxing_voice: running the speech helper as a bounded, supervised process (child.cpp; an edge
# of its own, so that tests and other programs can speak too).
add_library(kouxing_voice STATIC voice.cpp child.cpp)
target_link_libraries(kouxing_voice PUBLIC kouxing_speech kouxing_frontend PRIVATE kouxing_support kouxing_warnings)

# kouxing_recording: a speaker's recording decoded by libsndfile (Debian's libsndfile1-dev: the
# formats a speech lab has, read by a well-kept library) and checked before any work.
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
add_library(kouxing_recording STATIC recording.cpp)
target_link_libraries(kouxing_recording PUBLIC kouxing_speech PRIVATE PkgConfig::SNDFILE kouxing_warnings)
