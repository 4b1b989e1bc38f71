// Loader of the alive table (assets/alive.yaml): the only file of alive/ that sees YAML.
#include <yaml-cpp/yaml.h>

#include <set>

#include "alive/table.h"
#include "support/numbers.h"
#include "support/yaml_strict.h"

namespace kouxing::alive {
namespace {

[[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) {
  throw InputError(mark.line + 1, mark.column + 1, message);
}

// A field of a group: its name, where it goes, and the range it must lie in.
template <class Group>
struct Field {
  const char* name;
  double Group::*member;
  double lo, hi;
};

template <class Group, std::size_t N>
Group readGroup(const YAML::Node& root, const char* name, const Field<Group> (&fields)[N]) {
  const YAML::Node node = root[name];
  if (!node) fail(root.Mark(), std::string("missing group '") + name + "'");
  if (!node.IsMap()) fail(node.Mark(), std::string("'") + name + "' must be a map of its fields");
  Group g;
  std::set<std::string> known{"source"};
  for (const auto& f : fields) known.insert(f.name);
  for (const auto& kv : node)
    if (!known.count(kv.first.as<std::string>()))
      fail(kv.first.Mark(), std::string("unknown field '") + kv.first.as<std::string>() + "' in " + name);
  const YAML::Node source = node["source"];
  if (!source || !source.IsScalar() || source.as<std::string>().empty())
    fail(source ? source.Mark() : node.Mark(), std::string(name) + ".source must say where its numbers come from");
  g.source = source.as<std::string>();
  for (const auto& f : fields) {
    const YAML::Node v = node[f.name];
    if (!v) fail(node.Mark(), std::string("missing field '") + f.name + "' in " + name);
    double x = 0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(v.Mark(), std::string(name) + "." + f.name + " must be a number");
    }
    if (!(x >= f.lo && x <= f.hi))
      fail(v.Mark(), std::string(name) + "." + f.name + " must be from " + support::shortest(float(f.lo)) + " to " +
                         support::shortest(float(f.hi)));
    g.*f.member = x;
  }
  return g;
}

constexpr Field<BlinkTable> kBlink[] = {
    {"per_minute", &BlinkTable::perMinute, 0, 120},
    {"min_interval_ms", &BlinkTable::minIntervalMs, 100, 60000},
    {"close_ms", &BlinkTable::closeMs, 20, 1000},
    {"closed_ms", &BlinkTable::closedMs, 0, 1000},
    {"open_ms", &BlinkTable::openMs, 20, 2000},
    {"jitter", &BlinkTable::jitter, 0, 0.9},
    {"pause_window_ms", &BlinkTable::pauseWindowMs, 0, 10000},
    {"pause_preference", &BlinkTable::pausePreference, 0, 1},
    {"first_after_ms", &BlinkTable::firstAfterMs, 0, 60000},
};
constexpr Field<GazeTable> kGaze[] = {
    {"saccade_interval_ms", &GazeTable::saccadeIntervalMs, 100, 60000},
    {"saccade_degrees", &GazeTable::saccadeDegrees, 0, 15},
    {"saccade_base_ms", &GazeTable::saccadeBaseMs, 1, 200},
    {"saccade_ms_per_degree", &GazeTable::saccadeMsPerDegree, 0, 20},
    {"away_chance", &GazeTable::awayChance, 0, 1},
    {"away_degrees", &GazeTable::awayDegrees, 0, 25},
    {"away_hold_ms", &GazeTable::awayHoldMs, 50, 10000},
};
constexpr Field<HeadTable> kHead[] = {
    {"nod_degrees", &HeadTable::nodDegrees, 0, 15},
    {"phrase_end_nod_degrees", &HeadTable::phraseEndNodDegrees, 0, 15},
    {"nod_ms", &HeadTable::nodMs, 100, 3000},
    {"nod_share", &HeadTable::nodShare, 0, 1},
    {"min_nod_gap_ms", &HeadTable::minNodGapMs, 0, 10000},
    {"pitch_per_octave", &HeadTable::pitchPerOctave, 0, 15},
    {"yaw_degrees", &HeadTable::yawDegrees, 0, 15},
    {"roll_degrees", &HeadTable::rollDegrees, 0, 15},
    {"drift_ms", &HeadTable::driftMs, 50, 10000},
    {"settle_ms", &HeadTable::settleMs, 50, 10000},
};
constexpr Field<BrowTable> kBrows[] = {
    {"raise", &BrowTable::raise, 0, 1},
    {"share", &BrowTable::share, 0, 1},
    {"raise_ms", &BrowTable::raiseMs, 50, 5000},
};

AliveTable parseChecked(std::string_view text) {
  const YAML::Node root = support::loadYamlDocument(text);
  if (const auto twice = support::firstDuplicateKey(root)) fail(twice->first, "'" + twice->second + "' given twice");
  if (!root.IsMap()) fail(root.Mark(), "an alive table is a map (see docs/formats.md)");
  static const std::set<std::string> kGroups = {"source", "blink", "gaze", "head", "brows"};
  for (const auto& kv : root)
    if (!kGroups.count(kv.first.as<std::string>()))
      fail(kv.first.Mark(), "unknown group '" + kv.first.as<std::string>() + "'");
  AliveTable t;
  const YAML::Node source = root["source"];
  if (!source || !source.IsScalar() || source.as<std::string>().empty())
    fail(source ? source.Mark() : root.Mark(), "'source' must say where the numbers come from");
  t.source = source.as<std::string>();
  t.blink = readGroup(root, "blink", kBlink);
  t.gaze = readGroup(root, "gaze", kGaze);
  t.head = readGroup(root, "head", kHead);
  t.brows = readGroup(root, "brows", kBrows);
  const YAML::Node blink = root["blink"];
  if (t.blink.perMinute * t.blink.minIntervalMs > 60000)
    fail(blink["per_minute"].Mark(), "blink.per_minute cannot be reached with blinks min_interval_ms apart");
  return t;
}

}  // namespace

AliveTable parseAliveTable(std::string_view text) {
  try {
    return parseChecked(text);
  } catch (const YAML::Exception& e) {
    throw InputError(support::yamlLine(e), support::yamlColumn(e), support::yamlMessage(e));
  }
}

}  // namespace kouxing::alive
