add_executable(lexgen lexgen.cpp)
target_link_libraries(lexgen PRIVATE kouxing_frontend yaml-cpp ICU::i18n ICU::uc kouxing_warnings)

add_executable(headprep headprep.cpp)
target_link_libraries(headprep PRIVATE kouxing_gltf kouxing_muscle kouxing_warnings)
