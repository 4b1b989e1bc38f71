# kouxing_export: the muscle core's motion for other rigs, without GL: the morph basis fitted
# to its deformations, the named shapes (ARKit, Oculus visemes, VRM) and their per-frame
# weights. Eigen (Debian libeigen3-dev, header-only) does the fitting's linear algebra: the
# Gram matrix of the poses and its symmetric eigendecomposition, which would otherwise be
# hand-written numerics.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(kouxing_export STATIC shapes.cpp basis.cpp solve.cpp formats.cpp armature.cpp)
target_link_libraries(kouxing_export PUBLIC kouxing_muscle kouxing_visemes kouxing_frontend PRIVATE Eigen3::Eigen yaml-cpp kouxing_support kouxing_warnings)
# Eigen's templates are some hundred times slower unoptimised: the fit stays optimised in Debug
# and sanitizer builds (which still instrument it), or the sanitizer pass's exports take minutes.
set_source_files_properties(basis.cpp solve.cpp PROPERTIES COMPILE_OPTIONS "-O2")
