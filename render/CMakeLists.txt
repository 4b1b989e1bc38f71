add_library(kouxing_render STATIC image_size.cpp)
target_link_libraries(kouxing_render PUBLIC kouxing_muscle TinyGLTF::TinyGLTF glfw OpenGL::OpenGL OpenGL::EGL PRIVATE kouxing_warnings)
