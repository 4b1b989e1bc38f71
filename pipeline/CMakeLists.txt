# kouxing_assets: kouxing's data read by path (the lexicon, tables, head and rig) and the rig's
# calibration to the lip targets, and the batch manifest's lines; no GL, so that tools that read or
# fit a head link none.
add_library(kouxing_assets STATIC assets.cpp calibration.cpp manifest.cpp)
target_link_libraries(kouxing_assets PUBLIC kouxing_frontend kouxing_visemes kouxing_coart kouxing_alive kouxing_muscle kouxing_gltf kouxing_export
  kouxing_support PRIVATE kouxing_warnings)

# kouxing_pipeline: the stages composed (text → phones → voice → curves → frames → a sink), the
# scripted regression and the key frames. What the CLI and the public library (api.cpp) are made of.
add_library(kouxing_pipeline STATIC pipeline.cpp check.cpp keyframes.cpp measures.cpp export.cpp)
target_link_libraries(kouxing_pipeline PUBLIC kouxing_assets kouxing_render kouxing_speech kouxing_voice kouxing_media kouxing_export
  PRIVATE yaml-cpp kouxing_warnings)
