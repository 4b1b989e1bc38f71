// The shape table loader (export/shapes.h): the only file of export/ that sees YAML.
#include "export/shapes.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "frontend/errors.h"
#include "support/yaml_strict.h"
#include "visemes/standards.h"

namespace kouxing::exporting {

namespace {

[[noreturn]] void fail(const YAML::Node& n, const std::string& message) {
  throw InputError(n.Mark().line + 1, n.Mark().column + 1, message);
}

constexpr std::array<std::string_view, kShapeSetCount> kSetNames = {"arkit", "oculus", "vrm"};

std::string scalar(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(n, what + " must be a text");
  return n.Scalar();
}

muscle::Controls poseOf(const YAML::Node& map, const std::string& where) {
  if (!map.IsMap()) fail(map, where + ": pose maps controls to values");
  muscle::Controls pose{};
  for (const auto& kv : map) {
    const std::string name = scalar(kv.first, where + ": a control");
    const auto control = muscle::controlFromName(name);
    if (!control) fail(kv.first, where + ": unknown control '" + name + "'");
    float v = 0;
    try {
      v = kv.second.as<float>();
    } catch (const YAML::Exception&) {
      fail(kv.second, where + ": " + name + " must be a number");
    }
    if (!(v >= muscle::controlMinimum(*control) && v <= 1))
      fail(kv.second,
           where + ": " + name + " must be between " + (muscle::controlMinimum(*control) < 0 ? "-1" : "0") + " and 1");
    pose[static_cast<int>(*control)] = v;
  }
  return pose;
}

NamedShape shapeOf(const std::string& name, const YAML::Node& entry, const visemes::VisemeTable& table,
                   const std::string& where) {
  if (!entry.IsMap()) fail(entry, where + " is a map: pose, class, follows or zero, and reason");
  NamedShape shape;
  shape.name = name;
  int ways = 0;
  for (const auto& kv : entry) {
    const std::string key = scalar(kv.first, where + ": a field");
    if (key == "reason") {
      shape.reason = scalar(kv.second, where + ": reason");
    } else if (key == "pose") {
      shape.pose = poseOf(kv.second, where), ++ways;
    } else if (key == "relative_to") {
      shape.relativeTo = poseOf(kv.second, where + " relative_to");
    } else if (key == "class") {
      const std::string cls = scalar(kv.second, where + ": class");
      int found = -1;
      for (int k = 0; k < visemes::kVisemeClassCount; ++k)
        if (visemes::visemeClassName(static_cast<visemes::VisemeClass>(k)) == cls) found = k;
      if (found < 0) fail(kv.second, where + ": unknown viseme class '" + cls + "'");
      shape.pose = table.classes[static_cast<std::size_t>(found)].target, ++ways;
    } else if (key == "follows") {
      std::string control = scalar(kv.second, where + ": follows");
      shape.followsNegative = control.starts_with('-');
      if (shape.followsNegative) control.erase(0, 1);
      shape.follows = muscle::controlFromName(control);
      if (!shape.follows || muscle::isSpeechControl(*shape.follows))
        fail(kv.second, where + ": follows names a control of the face beyond speech (blink_l … head_roll), not '" +
                            control + "'");
      if (shape.followsNegative && muscle::controlMinimum(*shape.follows) >= 0)
        fail(kv.second, where + ": " + control + " has no negative side");
      muscle::Controls pose{};
      pose[static_cast<int>(*shape.follows)] = shape.followsNegative ? -1.0f : 1.0f;
      shape.pose = pose, ++ways;
    } else if (key == "zero") {
      if (!kv.second.IsScalar() || kv.second.Scalar() != "true") fail(kv.second, where + ": zero is true or absent");
      ++ways;
    } else {
      fail(kv.first, where + ": unknown field '" + key + "' (pose, relative_to, class, follows, zero, reason)");
    }
  }
  if (ways != 1) fail(entry, where + " needs exactly one of pose, class, follows and zero");
  if (shape.relativeTo && !entry["pose"]) fail(entry, where + ": relative_to goes with pose");
  if (shape.reason.empty()) fail(entry, where + " needs a reason: what the shape is made of, and why");
  return shape;
}

ShapeTable parseChecked(std::string_view text, const visemes::VisemeTable& table) {
  const YAML::Node root = support::loadYamlDocument(text);
  if (const auto twice = support::firstDuplicateKey(root))
    throw InputError(twice->first.line + 1, twice->first.column + 1, "'" + twice->second + "' given twice");
  if (!root.IsMap()) fail(root, "a shape table is a map: source, arkit, oculus, vrm (docs/formats.md)");
  ShapeTable out;
  std::set<std::string> seenSets;
  for (const auto& kv : root) {
    const std::string key = scalar(kv.first, "a field");
    if (key == "source") {
      out.source = scalar(kv.second, "source");
      continue;
    }
    const auto set = shapeSetNamed(key);
    if (!set) fail(kv.first, "unknown field '" + key + "' (source, arkit, oculus, vrm)");
    seenSets.insert(key);
    if (!kv.second.IsMap()) fail(kv.second, key + " maps shape names to their definitions");
    const auto& names = shapeNames(*set);
    std::vector<std::optional<NamedShape>> shapes(names.size());
    for (const auto& entry : kv.second) {
      const std::string name = scalar(entry.first, key + ": a shape name");
      const auto at = std::find(names.begin(), names.end(), name);
      if (at == names.end()) fail(entry.first, key + ": '" + name + "' is not one of its shapes");
      shapes[static_cast<std::size_t>(at - names.begin())] = shapeOf(name, entry.second, table, key + " " + name);
    }
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (!shapes[k]) fail(kv.second, key + " lacks '" + std::string(names[k]) + "'");
      out.sets[static_cast<std::size_t>(*set)].push_back(std::move(*shapes[k]));
    }
  }
  if (out.source.empty()) fail(root, "the shape table needs a 'source' saying where its poses come from");
  for (auto name : kSetNames)
    if (!seenSets.count(std::string(name))) fail(root, "the shape table lacks '" + std::string(name) + "'");
  return out;
}

}  // namespace

std::string_view shapeSetName(ShapeSet set) { return kSetNames[static_cast<std::size_t>(set)]; }

std::optional<ShapeSet> shapeSetNamed(std::string_view name) {
  for (int k = 0; k < kShapeSetCount; ++k)
    if (kSetNames[static_cast<std::size_t>(k)] == name) return static_cast<ShapeSet>(k);
  return std::nullopt;
}

const std::vector<std::string_view>& shapeNames(ShapeSet set) {
  static const std::array<std::vector<std::string_view>, kShapeSetCount> names = {
      std::vector<std::string_view>(visemes::arkitShapeNames().begin(), visemes::arkitShapeNames().end()),
      {"viseme_sil", "viseme_PP", "viseme_FF", "viseme_TH", "viseme_DD", "viseme_kk", "viseme_CH", "viseme_SS",
       "viseme_nn", "viseme_RR", "viseme_aa", "viseme_E", "viseme_I", "viseme_O", "viseme_U"},
      {"aa", "ih", "ou", "ee", "oh", "blink"}};
  return names[static_cast<std::size_t>(set)];
}

ShapeTable parseShapeTable(std::string_view text, const visemes::VisemeTable& table) {
  try {
    return parseChecked(text, table);
  } catch (const YAML::Exception& e) {
    throw InputError(support::yamlLine(e), support::yamlColumn(e), support::yamlMessage(e));
  }
}

}  // namespace kouxing::exporting
