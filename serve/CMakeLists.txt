# kouxing_serve: the live service behind `kouxing serve` (serve/server.h). Its libraries, all
# Debian's:
#  - Boost.Beast and Boost.Asio 1.81 (libboost1.81-dev, header-only): HTTP and WebSocket on one
#    event loop. Debian's cpp-httplib (0.11) has no WebSocket; libwebsockets is C with its own
#    event loop, where Beast's sessions are plain C++ objects the tests can reason about;
#  - libsamplerate (libsamplerate0-dev): the speech at the sample rate a client asks for (its
#    sinc converter; writing one's own resampler well is a project of its own).
find_package(Boost 1.81 REQUIRED CONFIG COMPONENTS headers)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
add_library(kouxing_serve_core STATIC protocol.cpp sentence.cpp http.cpp)
target_link_libraries(kouxing_serve_core PUBLIC kouxing_pipeline kouxing_export kouxing_support
  PRIVATE PkgConfig::SAMPLERATE Boost::headers kouxing_warnings)
add_library(kouxing_serve STATIC server.cpp)
target_link_libraries(kouxing_serve PUBLIC kouxing_serve_core PRIVATE Boost::headers Threads::Threads kouxing_warnings)
target_compile_definitions(kouxing_serve PRIVATE BOOST_ASIO_NO_DEPRECATED)
target_include_directories(kouxing_serve PRIVATE ${PROJECT_BINARY_DIR}/include)
