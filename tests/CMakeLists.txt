find_package(GTest REQUIRED)
include(GoogleTest)

# Tests per module, each executable linking only what its stages link: the frontend's do not link
# GL, the stages' (visemes, coart, muscle, glTF, speech) neither; the renderer's do; the public
# API's link only libkouxing.so.
add_library(kouxing_test_data STATIC test_data.cpp)
target_link_libraries(kouxing_test_data PUBLIC kouxing_frontend kouxing_visemes kouxing_muscle PRIVATE kouxing_gltf
                      kouxing_warnings)
target_compile_definitions(kouxing_test_data PUBLIC KOUXING_TEST_DATA_DIR="${KOUXING_DATA_DIR}"
                           KOUXING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           KOUXING_SPEAK_PATH="${CMAKE_BINARY_DIR}/kouxing-speak"
                           KOUXING_CORPUS_SENTENCES="$<TARGET_FILE:corpus-sentences>")
target_include_directories(kouxing_test_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(KOUXING_SANITIZE)
  target_compile_definitions(kouxing_test_data PUBLIC KOUXING_SANITIZED)
endif()
add_dependencies(kouxing_test_data kouxing_data kouxing_rig corpus-sentences)
if(TARGET kouxing-speak)
  add_dependencies(kouxing_test_data kouxing-speak)
endif()

function(kouxing_test_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE kouxing_test_data GTest::gtest GTest::gtest_main kouxing_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

kouxing_test_executable(frontend_tests frontend_syllable_test.cpp frontend_pinyin_text_test.cpp frontend_han_test.cpp
  frontend_timing_test.cpp frontend_io_test.cpp support_test.cpp)
target_link_libraries(frontend_tests PRIVATE kouxing_support)
kouxing_test_executable(stage_tests coart_test.cpp rig_test.cpp muscle_test.cpp alive_test.cpp lips_test.cpp speech_test.cpp sync_test.cpp
  gltf_hostile_test.cpp recording_test.cpp contracts_test.cpp export_test.cpp architecture_test.cpp)
target_link_libraries(stage_tests PRIVATE kouxing_coart kouxing_alive kouxing_speech kouxing_voice kouxing_recording kouxing_gltf
  kouxing_export TinyGLTF::TinyGLTF yaml-cpp)
kouxing_test_executable(render_tests render_test.cpp subdivision_test.cpp modules_test.cpp export_scene_test.cpp
  look_test.cpp level_of_detail_test.cpp)
target_link_libraries(render_tests PRIVATE kouxing_coart kouxing_gltf kouxing_render kouxing_pipeline TinyGLTF::TinyGLTF)
kouxing_test_executable(viewer_tests viewer_test.cpp manifest_test.cpp)
target_link_libraries(viewer_tests PRIVATE kouxing_viewer_core kouxing_assets)
# image-compare A.png B.png: the render tolerance for the shell tests (image_difference.h).
add_executable(image-compare image_compare.cpp)
target_include_directories(image-compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(image-compare PRIVATE kouxing_render kouxing_warnings)
# The public API as a program sees it: <kouxing/kouxing.h> and libkouxing.so, nothing else.
add_executable(api_tests api_test.cpp)
target_link_libraries(api_tests PRIVATE kouxing_shared GTest::gtest GTest::gtest_main)
add_dependencies(api_tests kouxing_data kouxing_rig)
if(TARGET kouxing-speak)
  add_dependencies(api_tests kouxing-speak)
endif()
gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 60)

# Writes the crafted glTF files of crafted_gltf.h for hostile_test.sh.
add_executable(craft_glb craft_glb.cpp)
target_include_directories(craft_glb PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(craft_glb PRIVATE kouxing_warnings)

add_test(NAME cli_hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_test.sh $<TARGET_FILE:kouxing>
         $<TARGET_FILE:craft_glb> ${PROJECT_SOURCE_DIR} $<$<BOOL:${KOUXING_SANITIZE}>:sanitized>)

# Hostile helpers, recordings and alignments (issue 20), with the recordings craft-audio writes.
add_executable(craft-audio craft_audio.cpp)
target_link_libraries(craft-audio PRIVATE kouxing_warnings)
add_test(NAME cli_hostile_speech COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hostile_speech_test.sh $<TARGET_FILE:kouxing>
         $<TARGET_FILE:craft-audio> ${PROJECT_SOURCE_DIR})

add_test(NAME cli_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:kouxing>
         ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME rig_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rig_test.sh $<TARGET_FILE:kouxing>)

# The scripted regression over the phoneme case corpus (every viseme class and rule).
add_test(NAME check_regression COMMAND kouxing check ${CMAKE_CURRENT_SOURCE_DIR}/cases/regression.yaml
         --junit ${CMAKE_CURRENT_BINARY_DIR}/check-regression.xml)
# ... at the pace of speech (LIPS.md §3): the cases that set no pace of their own at 6 syllables
# a second, and every text case in the voice's timing at its pace (the default 4.5) and at 6.
add_test(NAME check_regression_at_6 COMMAND kouxing check ${CMAKE_CURRENT_SOURCE_DIR}/cases/regression.yaml --rate 6)
if(TARGET kouxing-speak)
  add_test(NAME check_regression_voice COMMAND kouxing check ${CMAKE_CURRENT_SOURCE_DIR}/cases/regression.yaml
           --voice espeak)
  add_test(NAME check_regression_voice_at_6 COMMAND kouxing check ${CMAKE_CURRENT_SOURCE_DIR}/cases/regression.yaml
           --voice espeak --rate 6)
endif()

# Sentences from Debian's fortunes-zh (read at test time, never committed) for the voice's
# corpus test: the full 3,000 in the release build, 40 under the sanitizers (the release pass runs
# the corpora; the sanitizers' share checks the code the corpus goes through).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENCC REQUIRED IMPORTED_TARGET opencc)
add_executable(corpus-sentences corpus_sentences.cpp)
target_link_libraries(corpus-sentences PRIVATE kouxing_frontend PkgConfig::OPENCC kouxing_warnings)
if(KOUXING_SANITIZE)
  set(KOUXING_VOICE_CORPUS 40 2)
else()
  set(KOUXING_VOICE_CORPUS 3000 12)
endif()
add_test(NAME voice_corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/voice_corpus.sh $<TARGET_FILE:kouxing>
         $<TARGET_FILE:corpus-sentences> /usr/share/games/fortunes ${KOUXING_VOICE_CORPUS})

# The lips' sync with the voice on the video's own frames and sound (tests/frame_sync.cpp): the
# release pass only, as it renders and decodes some 1,500 frames.
add_executable(frame-sync frame_sync.cpp)
target_include_directories(frame-sync PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(frame-sync PRIVATE kouxing_frontend kouxing_warnings)
if(NOT KOUXING_SANITIZE)
  add_test(NAME frame_sync COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/frame_sync.sh $<TARGET_FILE:kouxing>
           $<TARGET_FILE:frame-sync> ${PROJECT_SOURCE_DIR}/assets/durations.yaml ${CMAKE_CURRENT_BINARY_DIR}/frame-sync.txt)
  set_tests_properties(frame_sync PROPERTIES SKIP_RETURN_CODE 77)
endif()

# kouxing batch end to end (tests/batch_test.sh): a manifest with bad lines, killed and resumed,
# shards (GNU parallel, Slurm's and Kubernetes' variables) and --jobs against one run. 50 lines in
# the release pass, 12 under the sanitizers.
if(KOUXING_SANITIZE)
  set(KOUXING_BATCH_LINES 12)
else()
  set(KOUXING_BATCH_LINES 50)
endif()
add_test(NAME batch_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.sh $<TARGET_FILE:kouxing>
         ${KOUXING_BATCH_LINES} $<$<BOOL:${KOUXING_SANITIZE}>:sanitized>)

# kouxing export end to end (tests/export_test.sh): every format, one timing, the glTF validator.
add_test(NAME export_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_test.sh $<TARGET_FILE:kouxing>
         ${CMAKE_CURRENT_SOURCE_DIR} $<$<BOOL:${KOUXING_SANITIZE}>:sanitized>)
# Real clients play the export in headless Chromium: three.js against kouxing's own frames, and
# TalkingHead with kouxing's speakAudio object on its RPM avatar (tests/players_test.sh; the
# pictures are left in build/tests/players/). The release pass only.
if(NOT KOUXING_SANITIZE)
  add_test(NAME export_players COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/players_test.sh $<TARGET_FILE:kouxing>
           ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/players)
  set_tests_properties(export_players PROPERTIES SKIP_RETURN_CODE 77)
  # Blender's importer reads the shape keys and their action (tests/blender_test.sh); skipped
  # where Blender is not installed (set-up does not install it).
  add_test(NAME export_blender COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender_test.sh $<TARGET_FILE:kouxing>
           ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(export_blender PROPERTIES SKIP_RETURN_CODE 77)
endif()

# kouxing view in a window on a virtual display (tests/viewer_test.sh, under xvfb-run): frames,
# typing, reloading and the sound. The release pass only, and alone (its frames are timed against
# the audio clock); the pictures and logs are left in build/tests/viewer/.
find_program(XVFB_RUN xvfb-run)
if(NOT KOUXING_SANITIZE AND XVFB_RUN)
  add_test(NAME viewer_window COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" bash
           ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh $<TARGET_FILE:kouxing> $<TARGET_FILE:image-compare>
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer)
  set_tests_properties(viewer_window PROPERTIES RUN_SERIAL TRUE SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# The streaming API against the whole-file run (tests/stream_test.sh): frames, audio and the MP4.
add_executable(stream-dump stream_dump.cpp)
target_link_libraries(stream-dump PRIVATE kouxing_shared kouxing_warnings)
if(TARGET kouxing-speak)
  add_test(NAME api_stream_equals_say COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stream_test.sh $<TARGET_FILE:kouxing>
           $<TARGET_FILE:stream-dump>)
endif()

# The installed package (tests/installed_test.sh): `cmake --install` into a fresh prefix, examples/
# built against it, pkg-config, and the Python module. The release pass only (a sanitizer build's
# Python module does not import without preloading the runtime).
if(NOT KOUXING_SANITIZE)
  add_test(NAME installed_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_test.sh ${CMAKE_BINARY_DIR}
           ${PROJECT_SOURCE_DIR} "$<$<TARGET_EXISTS:kouxing_python>:${Python3_EXECUTABLE}>")
endif()

# kouxing serve on a free loopback port (tests/serve_test.sh): a sentence over WebSocket against
# say's WAV and phones, an interrupted one, 8 clients at once with one that never reads and one
# that sends garbage, foreign Origin and Host refused, POST /say, SIGTERM. serve-client is its
# WebSocket client (and bench/serve's).
find_package(Boost 1.81 REQUIRED CONFIG COMPONENTS headers)
find_package(Threads REQUIRED)
add_executable(serve-client serve_client.cpp)
target_link_libraries(serve-client PRIVATE Boost::headers Threads::Threads kouxing_warnings)
kouxing_test_executable(serve_tests serve_test.cpp)
target_link_libraries(serve_tests PRIVATE kouxing_serve)
add_test(NAME serve_live COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/serve_test.sh $<TARGET_FILE:kouxing>
         $<TARGET_FILE:serve-client> ${CMAKE_CURRENT_BINARY_DIR}/serve $<$<BOOL:${KOUXING_SANITIZE}>:sanitized>)
set_tests_properties(serve_live PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
# Its page in headless Chromium (tests/serve_page.sh): typed, spoken, open at /a/ and closed at
# /p/. The release pass only, as the other browser tests.
if(NOT KOUXING_SANITIZE)
  add_test(NAME serve_page COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/serve_page.sh $<TARGET_FILE:kouxing>
           ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/serve-page)
  set_tests_properties(serve_page PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
