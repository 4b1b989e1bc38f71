add_executable(lexgen lexgen.cpp)
target_link_libraries(lexgen PRIVATE kouxing_frontend yaml-cpp ICU::i18n ICU::uc kouxing_warnings)

# headprep: the default head prepared at set-up (its procedural teeth, gums and tongue in
# mouth_parts.cpp, head preparation beside the tool that does it), and its uncalibrated rig.
add_executable(headprep headprep.cpp mouth_parts.cpp)
target_link_libraries(headprep PRIVATE kouxing_gltf kouxing_muscle kouxing_warnings)

# rigcal: the default rig fitted to the lip targets at set-up (pipeline/calibration.h), as
# `kouxing rig --calibrate` does it, without the build running the kouxing program.
add_executable(rigcal rigcal.cpp)
target_link_libraries(rigcal PRIVATE kouxing_assets kouxing_warnings)
