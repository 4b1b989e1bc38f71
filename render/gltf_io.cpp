// GLB import/export with tinygltf (Debian's shared build: no TINYGLTF_IMPLEMENTATION here).
#include "render/gltf_io.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace kouxing::render {
namespace {

[[noreturn]] void fail(const std::string& why) { throw std::runtime_error("readGlbMeshes: " + why); }

// Reads accessor `index` as `components` floats or as indices, checking every bound.
template <typename Out>
std::vector<Out> readAccessor(const tinygltf::Model& m, int index, int components) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size()))
    fail("accessor " + std::to_string(index) + " is missing");
  const auto& a = m.accessors[index];
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m.bufferViews.size())) fail("accessor without buffer view");
  const auto& view = m.bufferViews[a.bufferView];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size())) fail("buffer view without buffer");
  const auto& buffer = m.buffers[view.buffer].data;
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  const int count = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (componentSize <= 0 || count != components) fail("accessor " + std::to_string(index) + " has an unexpected type");
  const std::size_t elementSize = static_cast<std::size_t>(componentSize) * count;
  const std::size_t stride = view.byteStride ? view.byteStride : elementSize;
  const std::size_t start = view.byteOffset + a.byteOffset;
  if (a.count > 0 && (start + stride * (a.count - 1) + elementSize > buffer.size() ||
                      start + stride * (a.count - 1) + elementSize > view.byteOffset + view.byteLength))
    fail("accessor " + std::to_string(index) + " reaches past its buffer");
  std::vector<Out> out;
  out.reserve(a.count * components);
  for (std::size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = buffer.data() + start + stride * i;
    for (int c = 0; c < components; ++c) {
      const unsigned char* q = p + static_cast<std::size_t>(c) * componentSize;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f;
          std::memcpy(&f, q, 4);
          if constexpr (std::is_integral_v<Out>) {
            fail("accessor " + std::to_string(index) + ": indices must be integers");
          } else {
            if (!std::isfinite(f) || std::fabs(f) > 1e6f)
              fail("accessor " + std::to_string(index) + " holds a value that is not a finite coordinate");
            out.push_back(f);
          }
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t u;
          std::memcpy(&u, q, 4);
          out.push_back(static_cast<Out>(u));
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t u;
          std::memcpy(&u, q, 2);
          out.push_back(static_cast<Out>(u));
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out.push_back(static_cast<Out>(*q)); break;
        default: fail("accessor " + std::to_string(index) + " has an unsupported component type");
      }
    }
  }
  return out;
}

glm::mat4 nodeMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]);
    return m;
  }
  glm::mat4 m(1);
  if (n.translation.size() == 3) m = glm::translate(m, glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)
    m *= glm::mat4_cast(glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                                  static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2])));
  if (n.scale.size() == 3) m = glm::scale(m, glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

}  // namespace

std::vector<muscle::Mesh> readGlbMeshes(std::string_view bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (bytes.size() < 12 || std::memcmp(bytes.data(), "glTF", 4) != 0) fail("not a binary glTF (GLB) file");
  if (!loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                   static_cast<unsigned int>(bytes.size())))
    fail(err.empty() ? "tinygltf could not read it" : err);
  std::vector<muscle::Mesh> out;
  std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1));
  std::vector<bool> visited(model.nodes.size(), false);
  // Walk the scene graph from the roots (or every node if there is no scene).
  std::vector<std::pair<int, glm::mat4>> stack;
  if (!model.scenes.empty()) {
    const int s =
        model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size()) ? model.defaultScene : 0;
    for (int n : model.scenes[s].nodes) stack.emplace_back(n, glm::mat4(1));
  } else {
    for (int n = 0; n < static_cast<int>(model.nodes.size()); ++n) stack.emplace_back(n, glm::mat4(1));
  }
  while (!stack.empty()) {
    auto [n, parent] = stack.back();
    stack.pop_back();
    if (n < 0 || n >= static_cast<int>(model.nodes.size()) || visited[n]) continue;
    visited[n] = true;
    const auto& node = model.nodes[n];
    const glm::mat4 m = parent * nodeMatrix(node);
    for (int c : node.children) stack.emplace_back(c, m);
    if (node.mesh < 0 || node.mesh >= static_cast<int>(model.meshes.size())) continue;
    const auto& mesh = model.meshes[node.mesh];
    for (const auto& prim : mesh.primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
      auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) fail("mesh '" + mesh.name + "' has no positions");
      muscle::Mesh part;
      part.name = mesh.name.empty() ? node.name : mesh.name;
      const auto xyz = readAccessor<float>(model, pos->second, 3);
      for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        part.positions.emplace_back(m * glm::vec4(xyz[i], xyz[i + 1], xyz[i + 2], 1));
      if (prim.indices >= 0) {
        part.indices = readAccessor<std::uint32_t>(model, prim.indices, 1);
      } else {
        for (std::uint32_t i = 0; i < part.positions.size(); ++i) part.indices.push_back(i);
      }
      if (part.indices.size() % 3) fail("mesh '" + part.name + "' has an incomplete triangle");
      for (auto i : part.indices)
        if (i >= part.positions.size()) fail("mesh '" + part.name + "' has an index past its vertices");
      muscle::computeNormals(part);
      out.push_back(std::move(part));
    }
  }
  if (out.empty()) fail("the file has no triangle meshes");
  return out;
}

muscle::Head readHeadGlb(std::string_view bytes) {
  muscle::Head head;
  bool named = false;
  auto meshes = readGlbMeshes(bytes);
  for (auto& m : meshes)
    for (const auto& part : muscle::kHeadParts)
      if (m.name == part.name) {
        head.*part.member = std::move(m);
        named = true;
        break;
      }
  if (!named) head.skin = std::move(meshes.front());
  return head;
}

std::string writeHeadGlb(const muscle::Head& head) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "kouxing";
  model.buffers.emplace_back();
  auto& data = model.buffers[0].data;
  auto addView = [&](const void* p, std::size_t bytes, int target) {
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data.size();
    v.byteLength = bytes;
    v.target = target;
    data.insert(data.end(), static_cast<const unsigned char*>(p), static_cast<const unsigned char*>(p) + bytes);
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size() - 1);
  };
  auto addVec3 = [&](const std::vector<glm::vec3>& v, bool bounds) {
    tinygltf::Accessor a;
    a.bufferView = addView(v.data(), v.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = v.size();
    if (bounds) {
      glm::vec3 lo(1e30f), hi(-1e30f);
      for (const auto& p : v) lo = glm::min(lo, p), hi = glm::max(hi, p);
      a.minValues = {lo.x, lo.y, lo.z};
      a.maxValues = {hi.x, hi.y, hi.z};
    }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  };
  tinygltf::Scene scene;
  for (const auto& part : muscle::kHeadParts) {
    const char* name = part.name;
    const muscle::Mesh* mesh = &(head.*part.member);
    if (mesh->positions.empty()) continue;
    muscle::Mesh m = *mesh;
    if (m.normals.size() != m.positions.size()) muscle::computeNormals(m);
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = addVec3(m.positions, true);
    prim.attributes["NORMAL"] = addVec3(m.normals, false);
    tinygltf::Accessor idx;
    idx.bufferView = addView(m.indices.data(), m.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    idx.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    idx.type = TINYGLTF_TYPE_SCALAR;
    idx.count = m.indices.size();
    model.accessors.push_back(idx);
    prim.indices = static_cast<int>(model.accessors.size() - 1);
    tinygltf::Mesh gm;
    gm.name = name;
    gm.primitives.push_back(prim);
    model.meshes.push_back(gm);
    tinygltf::Node node;
    node.name = name;
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  writer.WriteGltfSceneToStream(&model, out, false, true);
  return out.str();
}

}  // namespace kouxing::render
