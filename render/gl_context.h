// OpenGL contexts, kept apart from the renderer (as bgfx keeps its platform layer): the renderer draws into its
// own framebuffer objects and needs only a current context.
#pragma once

#include <memory>
#include <string>

namespace kouxing::render {

// A headless OpenGL 3.3 core context through EGL on Mesa's surfaceless platform (llvmpipe on
// a machine without a GPU, the vendor driver on one with a GPU). No window, no display.
class EglHeadlessContext {
 public:
  // Throws std::runtime_error saying which EGL step failed.
  EglHeadlessContext();
  ~EglHeadlessContext();
  EglHeadlessContext(const EglHeadlessContext&) = delete;
  EglHeadlessContext& operator=(const EglHeadlessContext&) = delete;

  void makeCurrent();
  std::string rendererName() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace kouxing::render
