// The headless renderer: draws a head into an offscreen multisampled framebuffer and reads
// the pixels back. Needs a current OpenGL 3.3 core context (gl_context.h); knows nothing of
// windows. Shading: wrapped diffuse with a warm subsurface-like term for skin, a soft
// specular, separate materials for teeth, gums, tongue and eyes, and a darkened mouth interior.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "muscle/mesh.h"
#include "render/image_size.h"

namespace kouxing::render {

enum class View { Front, Side, ThreeQuarter };
View viewFromName(const std::string& name);  // "front", "side", "three-quarter"; throws otherwise

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first
};

struct RenderOptions {
  ImageSize size;
  View view = View::Front;
  glm::vec3 background{0.16f, 0.17f, 0.19f};
  int samples = 4;  // MSAA
  // What to frame: the whole head by default (its bounding sphere, with room around it), the
  // head filling the frame top to bottom (`fill`), or a sphere (centre, radius in metres) such
  // as the mouth for close-ups (`framed`).
  bool fill = false;
  bool framed = false;
  glm::vec3 frameCentre{0};
  float frameRadius = 0.05f;
};

class Renderer {
 public:
  // Uploads the head's meshes; the camera frames the skin's bounding box.
  explicit Renderer(const muscle::Head& head);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Replaces vertex positions and normals (same topology), e.g. a posed frame.
  void update(const muscle::Head& posed);
  Image draw(const RenderOptions& options);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Places images side by side (same height).
Image sideBySide(const Image& left, const Image& right);
// An opaque image of one colour, and another image copied into it at (x, y), clipped.
Image blankImage(int width, int height, std::array<std::uint8_t, 3> rgb);
void paste(Image& into, const Image& from, int x, int y);

}  // namespace kouxing::render
