find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(PNG REQUIRED)
# Labels on key-frame sheets: FreeType renders the glyphs, fontconfig finds the font
# (fonts-dejavu-core: Latin, tone marks and IPA); both Debian's, both what desktops use.
find_package(Freetype REQUIRED)
find_package(Fontconfig REQUIRED)
add_library(kouxing_render STATIC image_size.cpp gltf_io.cpp gl_context.cpp renderer.cpp png.cpp text.cpp)
target_link_libraries(kouxing_render PUBLIC kouxing_muscle TinyGLTF::TinyGLTF
  PRIVATE PkgConfig::EPOXY PNG::PNG Freetype::Freetype Fontconfig::Fontconfig glfw OpenGL::EGL kouxing_warnings)
