// craft_glb DIR: writes the crafted glTF files of tests/crafted_gltf.h into DIR, for the CLI's
// hostile-input tests (tests/hostile_test.sh), plus a good triangle.gltf with triangle.bin
// beside it and buffers.txt, the names with the message each must be refused with.
#include <fstream>
#include <iostream>
#include <string>

#include "tests/crafted_gltf.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: craft_glb DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream out(dir + "/" + name, std::ios::binary);
    out << bytes;
    return static_cast<bool>(out);
  };
  std::string list;
  for (const auto& f : kouxing::test::craftedFiles()) {
    if (!write(f.name, f.bytes)) return 1;
    list += std::string(f.name) + "\t" + f.refusal + "\n";
  }
  const bool ok =
      write("triangle.bin", kouxing::test::triangleBytes()) &&
      write("triangle.gltf", kouxing::test::triangleJson("{\"byteLength\": 36, \"uri\": \"triangle.bin\"}")) &&
      write("crafted.tsv", list);
  return ok ? 0 : 1;
}
