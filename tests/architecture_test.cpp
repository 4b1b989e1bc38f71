// docs/architecture.md's module table cannot drift from the build: every folder that builds a
// target is a row, with exactly the targets its CMakeLists.txt makes, and every #include of one
// module's header from another's source goes up the table, never down (one-way dependencies).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Row {
  std::string folder;  // "frontend", …; "(top)" for the project's own CMakeLists.txt
  std::set<std::string> targets;
};

// The rows of the table under "| module | target |", in order.
std::vector<Row> moduleTable() {
  std::istringstream doc(readText(fs::path(KOUXING_SOURCE_DIR) / "docs" / "architecture.md"));
  std::vector<Row> rows;
  std::string line;
  bool inTable = false;
  while (std::getline(doc, line)) {
    if (line.rfind("| module | target |", 0) == 0) {
      inTable = true;
      continue;
    }
    if (!inTable) continue;
    if (line.rfind("|---", 0) == 0) continue;
    if (line.rfind("| ", 0) != 0) break;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream cellsOf(line.substr(1));
    while (std::getline(cellsOf, cell, '|')) cells.push_back(cell);
    if (cells.size() < 2) continue;
    Row row;
    const std::string& module = cells[0];
    const auto tick = module.find('`');
    if (tick == std::string::npos) {
      row.folder = "(top)";
    } else {
      const std::string name = module.substr(tick + 1, module.find('`', tick + 1) - tick - 1);
      row.folder = name.substr(0, name.find('/'));
    }
    // the targets: each `name` in the second cell, before any →
    const std::string targets = cells[1].substr(0, cells[1].find("→"));
    for (std::size_t at = targets.find('`'); at != std::string::npos; at = targets.find('`', at + 1)) {
      const std::size_t end = targets.find('`', at + 1);
      row.targets.insert(targets.substr(at + 1, end - at - 1));
      at = end;
    }
    rows.push_back(row);
  }
  return rows;
}

// The targets a CMakeLists.txt makes (add_library, add_executable, pybind11_add_module; not
// INTERFACE or ALIAS libraries). (No std::regex: GCC 12 warns inside it under the sanitizers.)
std::set<std::string> targetsOf(const fs::path& cmakeLists) {
  const std::string text = readText(cmakeLists);
  std::set<std::string> targets;
  for (const std::string command : {"add_library(", "add_executable(", "pybind11_add_module("})
    for (std::size_t at = text.find(command); at != std::string::npos; at = text.find(command, at + 1)) {
      if (at > 0 && (std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_')) continue;
      const std::size_t name = at + command.size();
      const std::size_t end = text.find_first_of(" \t\n)", name);
      const std::size_t kind = text.find_first_not_of(" \t\n", end);
      const std::string next = text.substr(kind, text.find_first_of(" \t\n)", kind) - kind);
      if (next == "INTERFACE" || next == "ALIAS") continue;
      targets.insert(text.substr(name, end - name));
    }
  return targets;
}

const std::set<std::string> kNotModules = {"tests", "bench", "fuzz",   "examples", "build",
                                           "cmake", "docs",  "assets", "scripts"};

}  // namespace

TEST(Architecture, TheModuleTableNamesEveryFolderAndTarget) {
  const fs::path root = KOUXING_SOURCE_DIR;
  const std::vector<Row> rows = moduleTable();
  ASSERT_GT(rows.size(), 15u);
  std::map<std::string, std::set<std::string>> documented;
  for (const Row& row : rows) documented[row.folder].insert(row.targets.begin(), row.targets.end());
  documented.erase("include");
  // the project's own CMakeLists.txt: its shared library
  EXPECT_EQ(documented["(top)"], targetsOf(root / "CMakeLists.txt"));
  int folders = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name[0] == '.' || kNotModules.count(name) || name.rfind("build", 0) == 0) continue;
    if (!fs::exists(entry.path() / "CMakeLists.txt")) continue;
    ++folders;
    ASSERT_TRUE(documented.count(name)) << name << "/ builds targets but is not in docs/architecture.md's table";
    EXPECT_EQ(documented[name], targetsOf(entry.path() / "CMakeLists.txt")) << name << "/'s targets";
  }
  EXPECT_GT(folders, 15);
}

TEST(Architecture, IncludesGoUpTheTable) {
  const fs::path root = KOUXING_SOURCE_DIR;
  const std::vector<Row> rows = moduleTable();
  std::map<std::string, std::size_t> rank;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (!rank.count(rows[k].folder)) rank[rows[k].folder] = k;
  int checked = 0;
  for (const auto& [folder, place] : rank) {
    if (folder == "(top)" || !fs::is_directory(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const auto ext = entry.path().extension();
      if (ext != ".cpp" && ext != ".h") continue;
      const std::string text = readText(entry.path());
      const std::string directive = "#include \"";
      for (std::size_t at = text.find(directive); at != std::string::npos; at = text.find(directive, at + 1)) {
        const std::size_t name = at + directive.size(), slash = text.find_first_of("/\"\n", name);
        if (slash == std::string::npos || text[slash] != '/') continue;
        const std::string used = text.substr(name, slash - name);
        if (used == folder || !rank.count(used)) continue;
        ++checked;
        EXPECT_LE(rank[used], place) << fs::relative(entry.path(), root).string() << " includes " << used
                                     << "/, which docs/architecture.md's table puts below " << folder << "/";
      }
    }
  }
  EXPECT_GT(checked, 100);
}
