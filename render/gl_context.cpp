#include "render/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <stdexcept>

#include "kouxing/error.h"

namespace kouxing::render {

struct EglHeadlessContext::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

EglHeadlessContext::EglHeadlessContext() : state_(std::make_unique<State>()) {
  auto fail = [](const char* step) {
    return std::runtime_error(std::string("EglHeadlessContext: ") + step + " failed (EGL error 0x" + [] {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%x", static_cast<unsigned>(eglGetError()));
      return std::string(buf);
    }() + "); is Mesa's EGL (libegl-mesa0) installed?");
  };
  state_->display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (state_->display == EGL_NO_DISPLAY) throw fail("eglGetPlatformDisplayEXT(surfaceless)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(state_->display, &major, &minor)) throw fail("eglInitialize");
  if (!eglBindAPI(EGL_OPENGL_API)) throw fail("eglBindAPI(OpenGL)");
  const EGLint attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  state_->context = eglCreateContext(state_->display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (state_->context == EGL_NO_CONTEXT) throw fail("eglCreateContext(3.3 core)");
  makeCurrent();
}

EglHeadlessContext::~EglHeadlessContext() {
  if (state_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (state_->context != EGL_NO_CONTEXT) eglDestroyContext(state_->display, state_->context);
    // No eglTerminate: the display is shared by the whole process (EGL returns the same one
    // to the next context), and terminating it unloads Mesa's driver, whose leftover
    // allocations LeakSanitizer would then report as leaks it cannot even name.
  }
}

void EglHeadlessContext::makeCurrent() {
  if (!eglMakeCurrent(state_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state_->context))
    throw Error(ErrorKind::Data, "the OpenGL driver cannot make kouxing's context current (eglMakeCurrent)");
}

std::string EglHeadlessContext::rendererName() const {
  const auto* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "unknown";
}

}  // namespace kouxing::render
