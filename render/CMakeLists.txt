find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(PNG REQUIRED)
add_library(kouxing_render STATIC image_size.cpp gltf_io.cpp gl_context.cpp renderer.cpp png.cpp)
target_link_libraries(kouxing_render PUBLIC kouxing_muscle TinyGLTF::TinyGLTF
  PRIVATE PkgConfig::EPOXY PNG::PNG glfw OpenGL::EGL kouxing_warnings)
