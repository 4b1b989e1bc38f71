// Viseme table loader: the only file of visemes/ that sees YAML.
#include <yaml-cpp/yaml.h>

#include <set>

#include "support/yaml_strict.h"
#include "visemes/table.h"

namespace kouxing::visemes {

Group groupOf(muscle::Control c) {
  using muscle::Control;
  if (c == Control::JawOpen) return Group::Jaw;
  if (c == Control::TongueTipUp || c == Control::TongueBackUp || c == Control::TongueOut) return Group::Tongue;
  return Group::Lips;
}

namespace {

[[noreturn]] void fail(const YAML::Node& n, const std::string& message) {
  throw InputError(n.Mark().line + 1, n.Mark().column + 1, message);
}

YAML::Node need(const YAML::Node& map, const char* key, const std::string& where) {
  if (!map.IsMap()) fail(map, where + " must be a map");
  YAML::Node n = map[key];
  if (!n) fail(map, where + " lacks '" + key + "'");
  return n;
}

float number(const YAML::Node& n, float lo, float hi, const std::string& what) {
  float v;
  try {
    v = n.as<float>();
  } catch (const YAML::Exception&) {
    fail(n, what + " must be a number");
  }
  if (!(v >= lo && v <= hi))
    fail(n, what + " must be between " + std::to_string(lo).substr(0, 4) + " and " + std::to_string(hi).substr(0, 4));
  return v;
}

VisemeClass classNamed(const YAML::Node& n) {
  const std::string name = n.as<std::string>();
  for (int k = 0; k < kVisemeClassCount; ++k)
    if (visemeClassName(static_cast<VisemeClass>(k)) == name) return static_cast<VisemeClass>(k);
  fail(n, "unknown viseme class '" + name + "'");
}

VisemeTable parseChecked(std::string_view text) {
  const YAML::Node root = support::loadYamlDocument(text);
  if (const auto twice = support::firstDuplicateKey(root))
    throw InputError(twice->first.line + 1, twice->first.column + 1, "'" + twice->second + "' given twice");
  if (!root.IsMap()) fail(root, "a viseme table is a map (docs/formats.md)");
  static const std::set<std::string> kKnown = {"source",         "exponent", "minimum_hold_ms", "rest_pause_ms",
                                               "running_speech", "phones",   "classes"};
  for (const auto& kv : root)
    if (!kKnown.count(kv.first.as<std::string>())) fail(kv.first, "unknown field '" + kv.first.as<std::string>() + "'");
  VisemeTable t;
  t.source = need(root, "source", "the table").as<std::string>();
  if (t.source.empty()) fail(root["source"], "'source' must say where the numbers come from");
  t.exponent = number(need(root, "exponent", "the table"), 0.5f, 4, "exponent");
  t.minimumHoldMs = static_cast<int>(number(need(root, "minimum_hold_ms", "the table"), 0, 1000, "minimum_hold_ms"));
  t.restPauseMs = static_cast<int>(number(need(root, "rest_pause_ms", "the table"), 0, 10000, "rest_pause_ms"));
  if (const YAML::Node running = root["running_speech"]) {
    if (!running.IsMap()) fail(running, "running_speech is a map (docs/formats.md)");
    static const std::set<std::string> kRunning = {"reference_syllable_ms", "closure_share", "closure_minimum_ms",
                                                   "closure_maximum_ms",    "onset_ms",      "release_ms",
                                                   "jaw_speed_per_s"};
    for (const auto& kv : running)
      if (!kRunning.count(kv.first.as<std::string>()))
        fail(kv.first, "unknown field '" + kv.first.as<std::string>() + "' in running_speech");
    RunningSpeech& r = t.runningSpeech;
    auto whole = [&](const char* key, int& field, float lo, float hi) {
      if (running[key]) field = static_cast<int>(number(running[key], lo, hi, key));
    };
    whole("reference_syllable_ms", r.referenceSyllableMs, 50, 5000);
    if (running["closure_share"]) r.closureShare = number(running["closure_share"], 0, 1, "closure_share");
    if (running["jaw_speed_per_s"]) r.jawSpeedPerS = number(running["jaw_speed_per_s"], 0, 1000, "jaw_speed_per_s");
    whole("closure_minimum_ms", r.closureMinimumMs, 0, 1000);
    whole("closure_maximum_ms", r.closureMaximumMs, 0, 1000);
    whole("onset_ms", r.onsetMs, 1, 1000);
    whole("release_ms", r.releaseMs, 1, 1000);
    if (r.closureMaximumMs < r.closureMinimumMs)
      fail(running, "closure_maximum_ms must not be below closure_minimum_ms");
  }

  const YAML::Node phones = need(root, "phones", "the table");
  if (!phones.IsMap()) fail(phones, "phones maps IPA phones to viseme classes");
  std::array<bool, frontend::kPhoneCount> seen{};
  for (const auto& kv : phones) {
    const std::string ipa = kv.first.as<std::string>();
    bool any = false;
    // One IPA name can stand for two roles (n as initial and coda): map every phone so named.
    for (int p = 0; p < frontend::kPhoneCount; ++p)
      if (frontend::ipa(static_cast<frontend::Phone>(p)) == ipa) {
        t.classOfPhone[p] = classNamed(kv.second);
        seen[p] = any = true;
      }
    if (!any) fail(kv.first, "unknown phone '" + ipa + "'");
  }
  for (int p = 0; p < frontend::kPhoneCount; ++p)
    if (!seen[p]) fail(phones, "phones lacks '" + std::string(frontend::ipa(static_cast<frontend::Phone>(p))) + "'");

  const YAML::Node classes = need(root, "classes", "the table");
  std::array<bool, kVisemeClassCount> have{};
  for (const auto& kv : classes) {
    const VisemeClass vc = classNamed(kv.first);
    const std::string where = "class " + kv.first.as<std::string>();
    ClassEntry& e = t.classes[static_cast<int>(vc)];
    for (const auto& field : kv.second)
      if (const auto key = field.first.as<std::string>(); key != "target" && key != "dominance" && key != "source")
        fail(field.first, where + ": unknown field '" + key + "'");
    const YAML::Node target = need(kv.second, "target", where);
    if (!target.IsMap()) fail(target, where + ": target maps controls to values");
    for (const auto& c : target) {
      const auto control = muscle::controlFromName(c.first.as<std::string>());
      if (!control) fail(c.first, where + ": unknown control '" + c.first.as<std::string>() + "'");
      e.target[static_cast<int>(*control)] =
          number(c.second, muscle::controlMinimum(*control), 1, where + ": " + c.first.as<std::string>());
    }
    const YAML::Node dominance = need(kv.second, "dominance", where);
    static const char* kGroups[] = {"lips", "jaw", "tongue"};
    auto triple = [&](const YAML::Node& d, const std::string& name) -> Dominance {
      if (!d.IsSequence() || d.size() != 3)
        fail(d, where + ": dominance." + name + " is [alpha, theta_before, theta_after]");
      return {number(d[0], 0.001f, 1, where + ": alpha"), number(d[1], 0.005f, 1, where + ": theta_before"),
              number(d[2], 0.005f, 1, where + ": theta_after")};
    };
    for (int g = 0; g < kGroupCount; ++g)
      e.dominance[g] = triple(need(dominance, kGroups[g], where + " dominance"), kGroups[g]);
    for (int k = 0; k < muscle::kControlCount; ++k)
      e.controlDominance[k] = e.dominance[static_cast<int>(groupOf(static_cast<muscle::Control>(k)))];
    // a control named in dominance overrides its group for that control
    for (const auto& d : dominance) {
      const std::string name = d.first.as<std::string>();
      if (name == "lips" || name == "jaw" || name == "tongue") continue;
      const auto control = muscle::controlFromName(name);
      if (!control) fail(d.first, where + ": dominance names no group or control '" + name + "'");
      e.controlDominance[static_cast<int>(*control)] = triple(d.second, name);
      e.perControl = true;
    }
    have[static_cast<int>(vc)] = true;
  }
  for (int k = 0; k < kVisemeClassCount; ++k)
    if (!have[k]) fail(classes, "classes lacks '" + std::string(visemeClassName(static_cast<VisemeClass>(k))) + "'");
  return t;
}

}  // namespace

VisemeTable parseVisemeTable(std::string_view text) {
  try {
    return parseChecked(text);
  } catch (const YAML::Exception& e) {
    throw InputError(support::yamlLine(e), support::yamlColumn(e), support::yamlMessage(e));
  }
}

}  // namespace kouxing::visemes
