# kouxing_gltf: glTF 2.0 heads read and written (tinygltf, Debian's shared build), without any
# GL: tools, fuzzers and tests that read a GLB link this and not the renderer's EGL, OpenSubdiv
# and FreeType. tinygltf is private: no tinygltf type is in the header. animated.cpp writes the
# exported scenes (morph targets, their animation, a camera) for other players.
add_library(kouxing_gltf STATIC gltf_io.cpp animated.cpp)
target_link_libraries(kouxing_gltf PUBLIC kouxing_muscle PRIVATE TinyGLTF::TinyGLTF kouxing_warnings)
