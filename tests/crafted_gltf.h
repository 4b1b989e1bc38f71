// Crafted glTF files for the hostile-input tests (tests/gltf_hostile_test.cpp, and through
// tests/craft_glb.cpp the CLI's tests/hostile_test.sh): each is small and breaks one promise a
// reader must not trust.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace kouxing::test {

// A GLB of `json` and, when not empty, a BIN chunk of `bin` (both padded to 4 bytes).
inline std::string glb(std::string json, std::string bin = {}) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  auto word = [](std::string& out, std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    out.append(b, 4);
  };
  std::string out = "glTF";
  word(out, 2);
  word(out, static_cast<std::uint32_t>(12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  word(out, static_cast<std::uint32_t>(json.size()));
  out += "JSON" + json;
  if (!bin.empty()) {
    word(out, static_cast<std::uint32_t>(bin.size()));
    out += std::string("BIN\0", 4) + bin;
  }
  return out;
}

// One triangle's three positions, as float32.
inline std::string triangleBytes() {
  const float p[9] = {0, 0, 0, 0.01f, 0, 0, 0, 0.01f, 0};
  return std::string(reinterpret_cast<const char*>(p), sizeof p);
}

// glTF JSON of one triangle mesh: `buffer` is the buffer object, `view` and `accessor` extra
// members of the buffer view and accessor (e.g. "\"byteOffset\": 4"), `node` of the node.
inline std::string triangleJson(const std::string& buffer = "{\"byteLength\": 36}", const std::string& view = "",
                                const std::string& accessor = "", const std::string& node = "") {
  auto member = [](const std::string& extra) { return extra.empty() ? std::string() : ", " + extra; };
  return "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [" + buffer +
         "], \"bufferViews\": [{\"buffer\": 0, \"byteLength\": 36" + member(view) +
         "}], \"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\"" +
         member(accessor) +
         "}], \"meshes\": [{\"name\": \"skin\", \"primitives\": [{\"attributes\": {\"POSITION\": 0}}]}]," +
         " \"nodes\": [{\"mesh\": 0" + member(node) + "}], \"scenes\": [{\"nodes\": [0]}]}";
}

struct CraftedFile {
  const char* name;  // also the file name craft_glb writes (.glb or .gltf)
  std::string bytes;
  const char* refusal;  // what the reader's message must say
};

// Every crafted file, each refused by the reader with its own message.
inline std::vector<CraftedFile> craftedFiles() {
  const std::string tri = triangleBytes();
  std::string deep = "{\"asset\": {\"version\": \"2.0\"}, \"extras\": ";
  deep += std::string(50000, '[') + std::string(50000, ']') + "}";
  return {
      // an accessor offset near 2^64: offset + length wraps around to a small number
      {"wrapping-offset.glb",
       glb(triangleJson("{\"byteLength\": 36}", "", "\"byteOffset\": 18446744073709551608"), tri), "overflows"},
      // a stride times a count that wraps around
      {"wrapping-stride.glb",
       glb(triangleJson("{\"byteLength\": 36}", "\"byteStride\": 252", "\"count\": 100000000000000000"), tri),
       "overflows"},
      // an accessor past the end of its view
      {"past-the-view.glb", glb(triangleJson("{\"byteLength\": 36}", "", "\"byteOffset\": 4"), tri),
       "reaches past its buffer view"},
      // a view past the end of its buffer
      {"past-the-buffer.glb", glb(triangleJson("{\"byteLength\": 36}", "\"byteOffset\": 1000"), tri), "reaches past"},
      // JSON nested 50,000 deep: the parser would recurse off the stack
      {"deep-nesting.glb", glb(deep), "nests deeper than 64 levels"},
      // a GLB that names a file on the system as its buffer
      {"external-buffer.glb", glb(triangleJson("{\"byteLength\": 36, \"uri\": \"/etc/passwd\"}")),
       "a GLB's buffers must be inside it"},
      // a node transform that sends the vertices to infinity
      {"infinite-transform.glb",
       glb(triangleJson("{\"byteLength\": 36}", "", "", "\"scale\": [1e38, 1e38, 1e38]"), tri), "out of range"},
      // the header's length disagrees with the file
      {"short-header.glb", glb(triangleJson(), tri).substr(0, 60), "the GLB header says"},
      // a .gltf whose buffers leave its folder
      {"parent-buffer.gltf", triangleJson("{\"byteLength\": 36, \"uri\": \"../triangle.bin\"}"), "no '..'"},
      {"absolute-buffer.gltf", triangleJson("{\"byteLength\": 36, \"uri\": \"/etc/passwd\"}"), "only a relative path"},
  };
}

}  // namespace kouxing::test
