# kouxing: the command line, argument parsing and printing over the pipeline (pipeline/) and the
# stages it shows one by one (phones, visemes, curves, measure, check).
add_executable(kouxing main.cpp common.cpp check.cpp say.cpp frame_workers.cpp export.cpp batch.cpp calibrate.cpp keyframes.cpp view.cpp serve.cpp)
target_link_libraries(kouxing PRIVATE kouxing_pipeline kouxing_viewer kouxing_serve kouxing_warnings)
add_dependencies(kouxing kouxing_data kouxing_web)
set_target_properties(kouxing PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
if(TARGET kouxing-speak)
  add_dependencies(kouxing kouxing-speak)  # the voice of `say`, a separate (GPL) program
endif()
