# libFuzzer targets, one per parser (KOUXING_FUZZ=ON with clang). Seeds: fuzz/corpus/<target>/.
foreach(target fuzz_syllable fuzz_analyse fuzz_textgrid fuzz_syllable_table fuzz_durations fuzz_lexicon)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE kouxing_frontend kouxing_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(${target} kouxing_data kouxing_rig)
endforeach()

foreach(target fuzz_gltf fuzz_gltf_json fuzz_rig fuzz_lip_targets)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE kouxing_gltf kouxing_muscle kouxing_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(${target} kouxing_data kouxing_rig)
endforeach()

add_executable(fuzz_viseme_table fuzz_viseme_table.cpp)
target_link_libraries(fuzz_viseme_table PRIVATE kouxing_coart kouxing_warnings)
target_link_options(fuzz_viseme_table PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_speech fuzz_speech.cpp)
target_link_libraries(fuzz_speech PRIVATE kouxing_speech kouxing_warnings)
target_link_options(fuzz_speech PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_recording fuzz_recording.cpp)
target_link_libraries(fuzz_recording PRIVATE kouxing_recording kouxing_warnings)
target_link_options(fuzz_recording PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_shapes fuzz_shapes.cpp)
target_link_libraries(fuzz_shapes PRIVATE kouxing_export kouxing_warnings)
target_link_options(fuzz_shapes PRIVATE -fsanitize=fuzzer)
add_dependencies(fuzz_shapes kouxing_data)

foreach(target fuzz_serve_message fuzz_serve_http)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE kouxing_serve_core kouxing_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(fuzz_alive_table fuzz_alive_table.cpp)
target_link_libraries(fuzz_alive_table PRIVATE kouxing_alive kouxing_warnings)
target_link_options(fuzz_alive_table PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_manifest fuzz_manifest.cpp)
target_link_libraries(fuzz_manifest PRIVATE kouxing_assets kouxing_warnings)
target_link_options(fuzz_manifest PRIVATE -fsanitize=fuzzer)

# the face and looks tables (the looks' loader is the renderer's), the viewer's script
foreach(pair "fuzz_face_table:kouxing_muscle" "fuzz_looks_table:kouxing_render" "fuzz_viewer_script:kouxing_viewer_core")
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 target)
  list(GET parts 1 library)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${library} kouxing_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
