# kouxing_pipeline: the stages composed (text → phones → voice → curves → frames → a sink) and
# the assets read by path. What the CLI, the public library (api.cpp) and the tools are made of.
add_library(kouxing_pipeline STATIC assets.cpp pipeline.cpp calibration.cpp check.cpp)
target_link_libraries(kouxing_pipeline PUBLIC kouxing_frontend kouxing_visemes kouxing_coart kouxing_muscle
  kouxing_gltf kouxing_render kouxing_speech kouxing_voice kouxing_media kouxing_support PRIVATE yaml-cpp kouxing_warnings)
