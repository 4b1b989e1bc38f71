// Fuzz target: the shape table loader (YAML, export/shapes.h) against the default viseme table.
// Whatever it accepts names every shape of every set once, in the set's order, each with a
// reason, and every pose inside the controls' ranges.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "export/shapes.h"
#include "frontend/errors.h"

namespace {

const kouxing::visemes::VisemeTable& defaultTable() {
  static const kouxing::visemes::VisemeTable table = [] {
    const char* data = std::getenv("KOUXING_DATA");
    std::ifstream in(std::string(data ? data : "assets") + "/visemes.yaml");
    std::ostringstream text;
    text << in.rdbuf();
    return kouxing::visemes::parseVisemeTable(text.str());
  }();
  return table;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kouxing;
  exporting::ShapeTable shapes;
  try {
    shapes = exporting::parseShapeTable(std::string_view(reinterpret_cast<const char*>(data), size), defaultTable());
  } catch (const InputError&) {
    return 0;
  }
  for (int s = 0; s < exporting::kShapeSetCount; ++s) {
    const auto set = static_cast<exporting::ShapeSet>(s);
    const auto& names = exporting::shapeNames(set);
    if (shapes[set].size() != names.size()) std::abort();
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto& shape = shapes[set][k];
      if (shape.name != names[k] || shape.reason.empty()) std::abort();
      for (const auto* pose : {&shape.pose, &shape.relativeTo})
        if (*pose)
          for (int c = 0; c < muscle::kControlCount; ++c)
            if (!((**pose)[c] >= muscle::controlMinimum(static_cast<muscle::Control>(c)) && (**pose)[c] <= 1))
              std::abort();
    }
  }
  return 0;
}
