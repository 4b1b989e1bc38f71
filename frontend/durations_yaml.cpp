// Loader for duration tables (assets/durations.yaml; format in docs/formats.md).
// The only file of the frontend's timing that sees YAML.
#include <yaml-cpp/yaml.h>

#include <set>

#include "frontend/errors.h"
#include "frontend/track.h"
#include "support/yaml_strict.h"

namespace kouxing::frontend {
namespace {

[[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) {
  throw InputError(mark.line + 1, mark.column + 1, message);
}

double positive(const YAML::Node& n, const std::string& what, double max) {
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n.Mark(), what + " must be a number");
  }
  if (!(v >= 0 && v <= max)) fail(n.Mark(), what + " must be between 0 and " + std::to_string(static_cast<int>(max)));
  return v;
}

const YAML::Node require(const YAML::Node& map, const char* key) {
  YAML::Node n = map[key];
  if (!n) fail(map.Mark(), std::string("missing field '") + key + "'");
  return n;
}

}  // namespace

namespace {
DurationModel parseChecked(std::string_view text);
}

DurationModel parseDurationModel(std::string_view text) {
  // Any conversion yaml-cpp refuses (a map where a string belongs, a complex key) becomes an
  // error at its place, like the checks of our own below.
  try {
    return parseChecked(text);
  } catch (const YAML::Exception& e) {
    throw InputError(support::yamlLine(e), support::yamlColumn(e), support::yamlMessage(e));
  }
}

namespace {
DurationModel parseChecked(std::string_view text) {
  YAML::Node root = support::loadYamlDocument(text);
  if (const auto twice = support::firstDuplicateKey(root)) fail(twice->first, "'" + twice->second + "' given twice");
  if (!root.IsMap()) fail(root.Mark(), "a duration table is a map (see docs/formats.md)");
  static const std::set<std::string> kKnown = {
      "source",   "reference_rate",         "phone_ms",          "tone_factor",      "phrase_final_factor",
      "pause_ms", "pauses_scale_with_rate", "utterance_lead_ms", "utterance_tail_ms"};
  for (const auto& kv : root)
    if (!kKnown.count(kv.first.as<std::string>()))
      fail(kv.first.Mark(), "unknown field '" + kv.first.as<std::string>() + "'");
  DurationModel m;
  YAML::Node source = require(root, "source");
  m.source = source.as<std::string>();
  if (m.source.empty()) fail(source.Mark(), "'source' must say where the numbers come from");
  m.referenceRate = positive(require(root, "reference_rate"), "reference_rate", 20);
  if (m.referenceRate <= 0) fail(root["reference_rate"].Mark(), "reference_rate must be above 0");

  const YAML::Node phones = require(root, "phone_ms");
  if (!phones.IsMap()) fail(phones.Mark(), "phone_ms maps phone classes to milliseconds");
  std::vector<bool> seen(kPhoneClassCount, false);
  for (const auto& kv : phones) {
    const std::string name = kv.first.as<std::string>();
    int found = -1;
    for (int c = 0; c < kPhoneClassCount; ++c)
      if (phoneClassName(static_cast<PhoneClass>(c)) == name) found = c;
    if (found < 0) fail(kv.first.Mark(), "unknown phone class '" + name + "'");
    m.phoneMs[found] = positive(kv.second, "phone_ms." + name, 2000);
    if (m.phoneMs[found] <= 0 && found != static_cast<int>(PhoneClass::Pause))
      fail(kv.second.Mark(), "phone_ms." + name + " must be above 0");
    seen[found] = true;
  }
  for (int c = 1; c < kPhoneClassCount; ++c)
    if (!seen[c])
      fail(phones.Mark(), "phone_ms lacks '" + std::string(phoneClassName(static_cast<PhoneClass>(c))) + "'");

  const YAML::Node tones = require(root, "tone_factor");
  if (!tones.IsMap()) fail(tones.Mark(), "tone_factor maps tones 1 to 5 to factors");
  for (const auto& kv : tones) {
    const std::string key = kv.first.as<std::string>();
    if (key.size() != 1 || key[0] < '1' || key[0] > '5')
      fail(kv.first.Mark(), "tone_factor: unknown tone '" + key + "' (tones are 1 to 5)");
  }
  for (int tone = 1; tone <= 5; ++tone) {
    YAML::Node f = tones[tone];
    if (!f) fail(tones.Mark(), "tone_factor lacks tone " + std::to_string(tone));
    m.toneFactor[tone] = positive(f, "tone_factor." + std::to_string(tone), 10);
    if (m.toneFactor[tone] <= 0) fail(f.Mark(), "tone factors must be above 0");
  }
  m.phraseFinalFactor = positive(require(root, "phrase_final_factor"), "phrase_final_factor", 10);

  const YAML::Node pauses = require(root, "pause_ms");
  if (!pauses.IsMap()) fail(pauses.Mark(), "pause_ms maps pause kinds to milliseconds");
  for (const auto& kv : pauses) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (int p = 1; p < static_cast<int>(Pause::Count); ++p) known |= key == pauseName(static_cast<Pause>(p));
    if (!known) fail(kv.first.Mark(), "pause_ms: unknown pause '" + key + "'");
  }
  for (int p = 1; p < static_cast<int>(Pause::Count); ++p) {
    const std::string name(pauseName(static_cast<Pause>(p)));
    YAML::Node v = pauses[name];
    if (!v) fail(pauses.Mark(), "pause_ms lacks '" + name + "'");
    m.pauseMs[p] = static_cast<int>(positive(v, "pause_ms." + name, 10000));
  }
  for (auto [key, field] :
       {std::pair{"utterance_lead_ms", &DurationModel::leadMs}, std::pair{"utterance_tail_ms", &DurationModel::tailMs}})
    if (YAML::Node v = root[key]) m.*field = static_cast<int>(positive(v, key, 5000));
  if (YAML::Node s = root["pauses_scale_with_rate"]) {
    try {
      m.pausesScaleWithRate = s.as<bool>();
    } catch (const YAML::Exception&) {
      fail(s.Mark(), "pauses_scale_with_rate must be true or false");
    }
  }
  return m;
}

}  // namespace

}  // namespace kouxing::frontend
