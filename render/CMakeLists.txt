find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(PNG REQUIRED)
# Labels on key-frame sheets: FreeType renders the glyphs, fontconfig finds the font
# (fonts-dejavu-core: Latin, tone marks and IPA); both Debian's, both what desktops use.
find_package(Freetype REQUIRED)
find_package(Fontconfig REQUIRED)
# The smooth skin: OpenSubdiv's CPU library (Debian's libosd-dev, Pixar's), Catmull–Clark
# stencils applied to the posed cage. Its CMake config names static libraries Debian does not
# ship (libosdCPU.a and libosdGPU.a; measured with Debian 12's libosd-dev 3.5.0), so the shared
# library and headers are found directly.
find_library(OSD_CPU_LIBRARY osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/far/stencilTableFactory.h REQUIRED)
# Fewer, larger triangles where the picture is small (render/level_of_detail.h): meshoptimizer's
# simplifier (Debian's libmeshoptimizer-dev 0.18), an edge collapser bounded by a distance from the
# surface, so that a portrait's triangles stop costing llvmpipe a 4×4 block of shading each.
find_package(meshoptimizer REQUIRED)
add_library(kouxing_render STATIC image_size.cpp gl_context.cpp renderer.cpp png.cpp text.cpp skin_paint.cpp
  subdivision.cpp materials.cpp openings.cpp groom.cpp shaders.cpp looks_yaml.cpp clothes.cpp skin_bake.cpp
  level_of_detail.cpp)
target_include_directories(kouxing_render SYSTEM PRIVATE ${OSD_INCLUDE_DIR})
# yaml-cpp only in looks_yaml.cpp, the loader of the looks table
target_link_libraries(kouxing_render PUBLIC kouxing_muscle
  PRIVATE yaml-cpp PkgConfig::EPOXY PNG::PNG ${OSD_CPU_LIBRARY} Freetype::Freetype Fontconfig::Fontconfig OpenGL::EGL meshoptimizer::meshoptimizer
  kouxing_warnings)
