// FaceRig ⇄ YAML. The only file of muscle/ that sees YAML. Format:
// docs/formats.md. Numbers are written in the shortest form that reads back exactly.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <set>
#include <sstream>

#include "muscle/calibrate.h"
#include "muscle/controls.h"
#include "muscle/rig.h"
#include "support/yaml_strict.h"

namespace kouxing::muscle {
namespace {

std::string num(float v) {
  if (std::isnan(v)) return ".nan";  // YAML's spelling, read back by yaml-cpp
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}
std::string vec(const glm::vec3& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }
std::string list(const std::vector<std::uint32_t>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\\\"") : c == '\\' ? std::string("\\\\") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string writeRigYaml(const FaceRig& r) {
  std::ostringstream o;
  o << "# kouxing face rig (docs/formats.md). Positions in metres, glTF space.\n";
  o << "kouxing_rig: " << kRigFormat << "\n";
  o << "source: " << quoted(r.source) << "\n";
  o << "skin_vertices: " << r.vertexCount << "\n";
  o << "mouth_width_m: " << num(r.mouthWidth) << "\n";
  o << "landmarks:\n";
  o << "  p0_left_corner: " << r.mouth.p0LeftCorner << "\n";
  o << "  p1_upper_lip_top: " << r.mouth.p1UpperLipTop << "\n";
  o << "  p2_lower_lip_bottom: " << r.mouth.p2LowerLipBottom << "\n";
  o << "  p3_centre: " << vec(r.mouth.p3Centre) << "\n";
  o << "  p4_right_corner: " << r.mouth.p4RightCorner << "\n";
  o << "contours:\n";
  o << "  upper_inner: " << list(r.mouth.upperInner) << "\n";
  o << "  lower_inner: " << list(r.mouth.lowerInner) << "\n";
  o << "  upper_outer: " << list(r.upperOuter) << "\n";
  o << "  lower_outer: " << list(r.lowerOuter) << "\n";
  o << "lip_tags:\n";
  o << "  upper: " << list(r.upperLip) << "\n";
  o << "  lower: " << list(r.lowerLip) << "\n";
  o << "jaw:\n  left_pivot: " << vec(r.jawPivotLeft) << "\n  right_pivot: " << vec(r.jawPivotRight) << "\n";
  o << "muscles:\n";
  for (const auto& m : r.muscles)
    o << "  - {name: " << m.name << ", head_vertex: " << m.headVertex << ", head: " << vec(m.head)
      << ", tail: " << vec(m.tail) << ", zone_deg: " << num(m.zoneDegrees)
      << ", falloff_start_m: " << num(m.falloffStart) << ", falloff_end_m: " << num(m.falloffEnd)
      << ", contraction_w: " << num(m.contraction) << "}\n";
  o << "sphincter: {centre: " << vec(r.orbicularis.centre) << ", semi_axis_x_m: " << num(r.orbicularis.semiAxisX)
    << ", semi_axis_y_m: " << num(r.orbicularis.semiAxisY) << ", depth_m: " << num(r.orbicularis.depth) << "}\n";
  o << "# maxima at control value 1: angles in radians, lengths as fractions of the mouth width\n"
       "# (muscle/rig.h); kouxing rig --calibrate fits them to measured lips (calibration below)\n";
  o << "amplitudes:\n";
  for (const auto& f : kAmplitudeFields) o << "  " << f.name << ": " << num(r.amplitudes.*f.member) << "\n";
  const WeightRegions& g = r.regions;
  auto ramp = [](const std::array<float, 2>& v) { return "[" + num(v[0]) + ", " + num(v[1]) + "]"; };
  o << "# how far the weights reach: each ramp [where its weight is 0, where it is 1]. The jaw carries\n"
       "# a vertex by three: across the slit (mouth widths W along the mouth's vertical from P3), ahead\n"
       "# of the jaw joints (metres along +Z from the pivots) and above the throat (W along +Y from P2);\n"
       "# the lips' region (Zhou & Wang 2008 eq. 2) is the lip ellipse scaled by reach, to depth_m behind\n";
  o << "regions:\n  jaw: {across_slit_w: " << ramp(g.jawAcrossSlitW)
    << ", ahead_of_pivots_m: " << ramp(g.jawAheadOfPivotsM) << ", above_throat_w: " << ramp(g.jawAboveThroatW) << "}\n";
  o << "  lips: {reach: " << num(g.lipReach) << ", depth_m: " << num(g.lipDepthM) << "}\n";
  if (!r.calibration.empty()) {
    o << "# measured on the posed mesh after calibration, as fractions of the rest mouth width W0;\n"
         "# range [lo, hi] (.nan: open), target: the fitted value or the middle of the range\n";
    o << "calibration:\n  source: " << quoted(r.calibrationSource) << "\n  residuals:\n";
    for (const auto& c : r.calibration)
      o << "    - {name: " << quoted(c.name) << ", measured: " << num(c.measured) << ", target: " << num(c.target)
        << ", range: [" << num(c.lo) << ", " << num(c.hi) << "]" << (c.fitted.empty() ? "" : ", fitted: " + c.fitted)
        << "}\n";
  }
  return o.str();
}

namespace {

[[noreturn]] void fail(const YAML::Node& n, const std::string& what) {
  const auto m = n.Mark();
  throw RigError(what, m.line >= 0 ? m.line + 1 : 0, m.line >= 0 ? m.column + 1 : 0);
}

// A number that is not NaN or infinite (yaml-cpp reads ".nan" and ".inf" as floats).
float finiteNumber(const YAML::Node& n, const std::string& part) {
  const float v = n.as<float>();
  if (!std::isfinite(v)) fail(n, part + " must be a finite number");
  return v;
}

// The document, with no key given twice in any map.
YAML::Node loadStrict(std::string_view text) {
  YAML::Node root = support::loadYamlDocument(text);
  if (const auto twice = support::firstDuplicateKey(root))
    throw RigError("'" + twice->second + "' given twice", twice->first.line + 1, twice->first.column + 1);
  return root;
}

YAML::Node need(const YAML::Node& map, const char* key, const std::string& part) {
  if (!map.IsMap()) fail(map, part + " must be a map");
  YAML::Node n = map[key];
  if (!n) fail(map, part + " lacks '" + key + "'");
  return n;
}

std::uint32_t vertex(const YAML::Node& n, std::size_t count, const std::string& part) {
  const auto v = n.as<long long>();
  if (v < 0 || static_cast<std::size_t>(v) >= count)
    fail(n, part + ": vertex " + std::to_string(v) + " is not on the mesh (it has " + std::to_string(count) + ")");
  return static_cast<std::uint32_t>(v);
}

std::vector<std::uint32_t> vertices(const YAML::Node& n, std::size_t count, const std::string& part) {
  if (!n.IsSequence()) fail(n, part + " must be a list of vertex indices");
  std::vector<std::uint32_t> out;
  for (const auto& e : n) out.push_back(vertex(e, count, part));
  return out;
}

glm::vec3 point(const YAML::Node& n, const std::string& part) {
  if (!n.IsSequence() || n.size() != 3) fail(n, part + " must be [x, y, z]");
  glm::vec3 p(finiteNumber(n[0], part), finiteNumber(n[1], part), finiteNumber(n[2], part));
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || glm::length(p) > 100.0f)
    fail(n, part + " is not a point near the head");
  return p;
}

float positive(const YAML::Node& n, const std::string& part) {
  const float v = n.as<float>();
  if (!(v > 0 && v < 10)) fail(n, part + " must be a positive length in metres");
  return v;
}

FaceRig parseChecked(std::string_view text, const Mesh& skin) {
  const YAML::Node root = loadStrict(text);
  if (!root.IsMap() || !root["kouxing_rig"]) fail(root, "not a kouxing rig (no 'kouxing_rig: VERSION')");
  const int version = root["kouxing_rig"].as<int>();
  if (version < 1 || version > kRigFormat)
    fail(root["kouxing_rig"],
         "a rig of format " + std::to_string(version) + "; kouxing reads formats 1 to " + std::to_string(kRigFormat));
  FaceRig r;
  const std::size_t n = skin.positions.size();
  r.source = need(root, "source", "the rig").as<std::string>();
  r.vertexCount = need(root, "skin_vertices", "the rig").as<std::size_t>();
  if (r.vertexCount != n)
    fail(root["skin_vertices"],
         "the rig is for a skin of " + std::to_string(r.vertexCount) + " vertices, this one has " + std::to_string(n));
  const YAML::Node lm = need(root, "landmarks", "the rig");
  r.mouth.p0LeftCorner = vertex(need(lm, "p0_left_corner", "landmarks"), n, "landmark P0");
  r.mouth.p1UpperLipTop = vertex(need(lm, "p1_upper_lip_top", "landmarks"), n, "landmark P1");
  r.mouth.p2LowerLipBottom = vertex(need(lm, "p2_lower_lip_bottom", "landmarks"), n, "landmark P2");
  r.mouth.p3Centre = point(need(lm, "p3_centre", "landmarks"), "landmark P3");
  r.mouth.p4RightCorner = vertex(need(lm, "p4_right_corner", "landmarks"), n, "landmark P4");
  const auto P = [&](std::uint32_t v) { return skin.positions[v]; };
  // The order the paper's axes need: corners wider than the lips are tall, P1 above P3 above P2,
  // P0 on the face's left (+x) of P4.
  if (!(P(r.mouth.p0LeftCorner).x > P(r.mouth.p4RightCorner).x))
    fail(lm, "landmarks: P0 (left corner) must lie at larger x than P4");
  if (!(P(r.mouth.p1UpperLipTop).y > r.mouth.p3Centre.y && r.mouth.p3Centre.y > P(r.mouth.p2LowerLipBottom).y))
    fail(lm, "landmarks: P1 must lie above P3, and P3 above P2");
  r.mouthWidth = glm::distance(P(r.mouth.p0LeftCorner), P(r.mouth.p4RightCorner));
  // written for the reader; when given it must agree with the corners it was measured between
  if (const YAML::Node w = root["mouth_width_m"])
    if (!(std::fabs(finiteNumber(w, "mouth_width_m") - r.mouthWidth) <= 0.01f * r.mouthWidth))
      fail(w, "mouth_width_m is not the distance between the rig's corners (" + std::to_string(r.mouthWidth) + ")");
  if (!(r.mouthWidth > glm::distance(P(r.mouth.p1UpperLipTop), P(r.mouth.p2LowerLipBottom))))
    fail(lm, "landmarks: the corners must be farther apart than the lip heights");
  const YAML::Node c = need(root, "contours", "the rig");
  r.mouth.upperInner = vertices(need(c, "upper_inner", "contours"), n, "contour upper_inner");
  r.mouth.lowerInner = vertices(need(c, "lower_inner", "contours"), n, "contour lower_inner");
  r.upperOuter = vertices(need(c, "upper_outer", "contours"), n, "contour upper_outer");
  r.lowerOuter = vertices(need(c, "lower_outer", "contours"), n, "contour lower_outer");
  for (const auto* contour : {&r.mouth.upperInner, &r.mouth.lowerInner, &r.upperOuter, &r.lowerOuter})
    if (contour->size() < 3 || contour->front() != r.mouth.p0LeftCorner || contour->back() != r.mouth.p4RightCorner)
      fail(c, "contours: each runs from P0 to P4 with at least one vertex between");
  const YAML::Node tags = need(root, "lip_tags", "the rig");
  r.upperLip = vertices(need(tags, "upper", "lip_tags"), n, "lip_tags upper");
  r.lowerLip = vertices(need(tags, "lower", "lip_tags"), n, "lip_tags lower");
  const std::set<std::uint32_t> upper(r.upperLip.begin(), r.upperLip.end());
  for (auto v : r.lowerLip)
    if (upper.count(v)) fail(tags, "lip_tags: vertex " + std::to_string(v) + " is tagged both upper and lower");
  const YAML::Node jaw = need(root, "jaw", "the rig");
  r.jawPivotLeft = point(need(jaw, "left_pivot", "jaw"), "jaw left_pivot");
  r.jawPivotRight = point(need(jaw, "right_pivot", "jaw"), "jaw right_pivot");
  if (glm::distance(r.jawPivotLeft, r.jawPivotRight) < 0.5f * r.mouthWidth)
    fail(jaw, "jaw: the pivots are too close together");
  const YAML::Node muscles = need(root, "muscles", "the rig");
  if (!muscles.IsSequence()) fail(muscles, "muscles must be a list");
  std::set<std::string> names;
  std::vector<bool> hasOwnContraction;  // older rigs give one contraction for all muscles
  for (const auto& m : muscles) {
    LinearMuscle lm2;
    lm2.name = need(m, "name", "a muscle").as<std::string>();
    const std::string part = "muscle " + lm2.name;
    if (!controlFromName(lm2.name)) fail(m["name"], part + ": no control of that name in the schema");
    if (!names.insert(lm2.name).second) fail(m["name"], part + " appears twice");
    lm2.headVertex = vertex(need(m, "head_vertex", part), n, part);
    lm2.head = point(need(m, "head", part), part + " head");
    lm2.tail = point(need(m, "tail", part), part + " tail");
    if (glm::distance(lm2.head, skin.positions[lm2.headVertex]) > 0.003f)
      fail(m["head"], part + ": the head point is off the mesh (more than 3 mm from its vertex)");
    lm2.zoneDegrees = finiteNumber(need(m, "zone_deg", part), part + " zone_deg");
    if (!(lm2.zoneDegrees > 0 && lm2.zoneDegrees < 90))
      fail(m["zone_deg"], part + ": zone_deg must be between 0 and 90");
    lm2.falloffStart = finiteNumber(need(m, "falloff_start_m", part), part + " falloff_start_m");
    lm2.falloffEnd = positive(need(m, "falloff_end_m", part), part + " falloff_end_m");
    if (!(lm2.falloffStart >= 0 && lm2.falloffStart < lm2.falloffEnd))
      fail(m["falloff_start_m"], part + ": falloff_start_m must be at least 0 and below falloff_end_m");
    if (glm::distance(lm2.head, lm2.tail) < 1e-4f) fail(m, part + ": head and tail coincide");
    if (const YAML::Node k = m["contraction_w"]) {
      lm2.contraction = finiteNumber(k, part + " contraction_w");
      if (!(lm2.contraction >= 0 && lm2.contraction <= 2)) fail(k, part + ": contraction_w must be between 0 and 2");
      hasOwnContraction.push_back(true);
    } else {
      hasOwnContraction.push_back(false);
    }
    r.muscles.push_back(lm2);
  }
  const YAML::Node s = need(root, "sphincter", "the rig");
  r.orbicularis.centre = point(need(s, "centre", "sphincter"), "sphincter centre");
  r.orbicularis.semiAxisX = positive(need(s, "semi_axis_x_m", "sphincter"), "sphincter semi_axis_x_m");
  r.orbicularis.semiAxisY = positive(need(s, "semi_axis_y_m", "sphincter"), "sphincter semi_axis_y_m");
  r.orbicularis.depth = positive(need(s, "depth_m", "sphincter"), "sphincter depth_m");
  const YAML::Node amplitudes = need(root, "amplitudes", "the rig");
  for (const auto& f : kAmplitudeFields) {
    const YAML::Node v = need(amplitudes, f.name, "amplitudes");
    const float x = finiteNumber(v, std::string("amplitudes: ") + f.name);
    if (!(x >= 0 && x <= 2)) fail(v, std::string("amplitudes: ") + f.name + " must be between 0 and 2");
    r.amplitudes.*f.member = x;
  }
  for (std::size_t i = 0; i < r.muscles.size(); ++i)
    if (!hasOwnContraction[i]) r.muscles[i].contraction = r.amplitudes.muscleContraction;
  if (const YAML::Node cal = root["calibration"]) {
    if (!cal.IsMap()) fail(cal, "calibration must be a map");
    if (cal["source"]) r.calibrationSource = cal["source"].as<std::string>();
    const YAML::Node residuals = need(cal, "residuals", "calibration");
    if (!residuals.IsSequence()) fail(residuals, "calibration residuals must be a list");
    for (const auto& e : residuals) {
      CalibrationResidual item;
      item.name = need(e, "name", "a calibration residual").as<std::string>();
      item.measured = finiteNumber(need(e, "measured", "a calibration residual"), "a calibration residual");
      item.target = finiteNumber(need(e, "target", "a calibration residual"), "a calibration residual");
      const YAML::Node range = need(e, "range", "a calibration residual");
      if (!range.IsSequence() || range.size() != 2) fail(range, "a calibration range is [lo, hi]");
      item.lo = range[0].as<float>();  // .nan: open, as written
      item.hi = range[1].as<float>();
      if (e["fitted"]) item.fitted = e["fitted"].as<std::string>();
      r.calibration.push_back(item);
    }
  }
  // Format 1 wrote ellipsoid regions that nothing read: such a rig gets the default reaches.
  if (version >= 2) {
    const YAML::Node regions = need(root, "regions", "the rig");
    if (!regions.IsMap()) fail(regions, "regions must be a map (jaw, lips)");
    const YAML::Node jawRegion = need(regions, "jaw", "regions"), lips = need(regions, "lips", "regions");
    auto ramp = [&](const char* key, float limit) {
      const YAML::Node v = need(jawRegion, key, "the jaw's region");
      if (!v.IsSequence() || v.size() != 2) fail(v, std::string("regions: jaw: ") + key + " must be [zero, one]");
      const std::array<float, 2> ends{finiteNumber(v[0], key), finiteNumber(v[1], key)};
      if (ends[0] == ends[1] || std::fabs(ends[0]) > limit || std::fabs(ends[1]) > limit)
        fail(v, std::string("regions: jaw: ") + key + "'s two ends must differ and lie within ±" + num(limit));
      return ends;
    };
    r.regions.jawAcrossSlitW = ramp("across_slit_w", 10);
    r.regions.jawAheadOfPivotsM = ramp("ahead_of_pivots_m", 1);
    r.regions.jawAboveThroatW = ramp("above_throat_w", 10);
    r.regions.lipReach = finiteNumber(need(lips, "reach", "the lips' region"), "reach");
    if (!(r.regions.lipReach > 1 && r.regions.lipReach <= 4))
      fail(lips["reach"], "regions: lips: reach must be above 1 (past the lip ellipse) and at most 4");
    r.regions.lipDepthM = finiteNumber(need(lips, "depth_m", "the lips' region"), "depth_m");
    if (!(r.regions.lipDepthM >= 0 && r.regions.lipDepthM <= 0.1f))
      fail(lips["depth_m"], "regions: lips: depth_m must be from 0 to 0.1 m");
  }
  return r;
}

MarkedMouthPoints parseMarkedChecked(std::string_view text, const Mesh& skin) {
  const YAML::Node root = loadStrict(text);
  if (!root.IsMap())
    fail(root, "a landmarks file maps p0_left_corner, p1_upper_lip_top, p2_lower_lip_bottom to points");
  static const std::set<std::string> kKnown = {"p0_left_corner", "p1_upper_lip_top", "p2_lower_lip_bottom", "source"};
  for (const auto& kv : root)
    if (!kKnown.count(kv.first.as<std::string>()))
      fail(kv.first, "unknown landmark '" + kv.first.as<std::string>() + "'");
  auto get = [&](const char* key) {
    const YAML::Node n = need(root, key, "the landmarks");
    glm::vec3 p = n.IsScalar() ? skin.positions[vertex(n, skin.positions.size(), key)] : point(n, key);
    float nearest = 1e30f;
    for (const auto& v : skin.positions) nearest = std::min(nearest, glm::distance(v, p));
    if (nearest > 0.003f)
      fail(n, std::string(key) + " is " + num(nearest * 1000) + " mm off the mesh (at most 3 mm allowed)");
    return p;
  };
  MarkedMouthPoints m{get("p0_left_corner"), get("p1_upper_lip_top"), get("p2_lower_lip_bottom")};
  if (!(m.p1UpperLipTop.y > m.p0LeftCorner.y && m.p0LeftCorner.y > m.p2LowerLipBottom.y))
    fail(root, "landmarks out of order: p1_upper_lip_top must lie above the corner, p2_lower_lip_bottom below it");
  if (!(m.p0LeftCorner.x > (m.p1UpperLipTop.x + m.p2LowerLipBottom.x) / 2 + 0.005f))
    fail(root,
         "landmarks out of order: p0_left_corner is the face's own left corner, at larger x than the lips' midline");
  return m;
}

}  // namespace

MarkedMouthPoints parseMarkedPoints(std::string_view text, const Mesh& skin) {
  if (skin.positions.empty()) throw RigError("the mesh has no vertices");
  try {
    return parseMarkedChecked(text, skin);
  } catch (const YAML::Exception& e) {
    throw RigError(support::yamlMessage(e), support::yamlLine(e), support::yamlColumn(e));
  }
}

namespace {

float optionalNumber(const YAML::Node& n, const std::string& part) {
  if (n.IsNull()) return std::numeric_limits<float>::quiet_NaN();
  const float v = n.as<float>();
  if (!std::isfinite(v)) fail(n, part + ": a number or null");
  return v;
}

Range range(const YAML::Node& n, const std::string& part) {
  if (!n.IsSequence() || n.size() != 2) fail(n, part + " must be [lo, hi] (null for an open end)");
  Range r{optionalNumber(n[0], part), optionalNumber(n[1], part)};
  if (std::isnan(r.lo) && std::isnan(r.hi)) fail(n, part + ": at least one end must be given");
  if (r.lo > r.hi) fail(n, part + ": lo is above hi");
  return r;
}

LipQuantity quantity(const YAML::Node& n) {
  const auto q = quantityFromName(n.as<std::string>());
  if (!q) fail(n, "unknown quantity '" + n.as<std::string>() + "'");
  return *q;
}

void onlyKeys(const YAML::Node& map, std::initializer_list<std::string_view> known, const std::string& part,
              bool quantitiesToo) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    if (quantitiesToo && quantityFromName(key)) continue;
    fail(kv.first, part + ": unknown field '" + key + "'");
  }
}

LipTargets parseTargetsChecked(std::string_view text) {
  const YAML::Node root = loadStrict(text);
  if (!root.IsMap()) fail(root, "lip targets: a map with source, rate, targets, fits and orderings");
  onlyKeys(root, {"source", "rate", "targets", "fits", "orderings"}, "lip targets", false);
  LipTargets t;
  t.source = need(root, "source", "lip targets").as<std::string>();
  t.rate = finiteNumber(need(root, "rate", "lip targets"), "lip targets: rate");
  if (!(t.rate >= 0.5f && t.rate <= 10)) fail(root["rate"], "rate must be between 0.5 and 10 syllables per second");
  const YAML::Node targets = need(root, "targets", "lip targets");
  if (!targets.IsSequence() || targets.size() == 0) fail(targets, "targets must be a list");
  std::set<std::string> names;
  for (const auto& e : targets) {
    LipTarget target;
    target.name = need(e, "name", "a target").as<std::string>();
    const std::string part = "target " + target.name;
    if (!names.insert(target.name).second) fail(e["name"], part + " appears twice");
    onlyKeys(e, {"name", "syllable", "phone", "reference_phone", "source"}, part, true);
    if (e["syllable"]) {
      target.syllable = e["syllable"].as<std::string>();
      target.syllablePlace = {e["syllable"].Mark().line + 1, e["syllable"].Mark().column + 1};
      target.phone = need(e, "phone", part).as<std::string>();
      target.phonePlace = {e["phone"].Mark().line + 1, e["phone"].Mark().column + 1};
    }
    if (e["reference_phone"]) {
      target.referencePhone = e["reference_phone"].as<std::string>();
      target.referencePlace = {e["reference_phone"].Mark().line + 1, e["reference_phone"].Mark().column + 1};
    }
    for (const auto& kv : e) {
      const auto q = quantityFromName(kv.first.as<std::string>());
      if (!q) continue;
      target.ranges.emplace_back(*q, range(kv.second, part + " " + kv.first.as<std::string>()));
      if (*q == LipQuantity::ProtrusionGain && target.referencePhone.empty())
        fail(kv.first, part + ": protrusion_gain needs a reference_phone");
    }
    if (target.ranges.empty()) fail(e, part + " has no range to check");
    t.targets.push_back(target);
  }
  const YAML::Node fits = need(root, "fits", "lip targets");
  if (!fits.IsSequence()) fail(fits, "fits must be a list");
  for (const auto& e : fits) {
    onlyKeys(e, {"amplitude", "target", "quantity", "value", "search"}, "a fit", false);
    LipFit f;
    f.amplitude = need(e, "amplitude", "a fit").as<std::string>();
    f.target = need(e, "target", "a fit").as<std::string>();
    if (!names.count(f.target)) fail(e["target"], "a fit names the target '" + f.target + "', which is not listed");
    f.quantity = quantity(need(e, "quantity", "a fit"));
    f.value = finiteNumber(need(e, "value", "a fit"), "a fit's value");
    if (!std::isfinite(f.value)) fail(e["value"], "a fit's value must be a number");
    f.bounds = range(need(e, "search", "a fit"), "a fit's search");
    if (!(f.bounds.lo >= 0 && f.bounds.hi <= 2 && f.bounds.lo < f.bounds.hi))
      fail(e["search"], "a fit's search is [lo, hi] with 0 <= lo < hi <= 2");
    t.fits.push_back(f);
  }
  const YAML::Node orderings = need(root, "orderings", "lip targets");
  if (!orderings.IsSequence()) fail(orderings, "orderings must be a list");
  for (const auto& e : orderings) {
    onlyKeys(e, {"quantity", "order"}, "an ordering", false);
    LipOrdering o;
    o.quantity = quantity(need(e, "quantity", "an ordering"));
    const YAML::Node order = need(e, "order", "an ordering");
    if (!order.IsSequence() || order.size() < 2) fail(order, "an order lists at least two groups of targets");
    for (const auto& g : order) {
      if (!g.IsSequence() || g.size() == 0) fail(g, "each group of an order is a list of target names");
      std::vector<std::string> group;
      for (const auto& n : g) {
        if (!names.count(n.as<std::string>())) fail(n, "an order names '" + n.as<std::string>() + "', not a target");
        group.push_back(n.as<std::string>());
      }
      o.groups.push_back(group);
    }
    t.orderings.push_back(o);
  }
  return t;
}

}  // namespace

LipTargets parseLipTargetsYaml(std::string_view text) {
  try {
    return parseTargetsChecked(text);
  } catch (const YAML::Exception& e) {
    throw RigError(support::yamlMessage(e), support::yamlLine(e), support::yamlColumn(e));
  }
}

FaceRig parseRigYaml(std::string_view text, const Mesh& skin) {
  FaceRig rig;
  try {
    rig = parseChecked(text, skin);
  } catch (const YAML::Exception& e) {
    throw RigError(support::yamlMessage(e), support::yamlLine(e), support::yamlColumn(e));
  }
  validateRig(rig, skin);  // the same checks as FaceModel's
  return rig;
}

void validateRig(const FaceRig& rig, const Mesh& skin) {
  const std::size_t n = skin.positions.size();
  if (rig.vertexCount != n)
    throw RigError("the rig is for a skin of " + std::to_string(rig.vertexCount) + " vertices, this one has " +
                   std::to_string(n));
  auto inside = [&](std::uint32_t v, const std::string& part) {
    if (v >= n)
      throw RigError(part + ": vertex " + std::to_string(v) + " is outside the skin (" + std::to_string(n) +
                     " vertices)");
  };
  auto allInside = [&](const std::vector<std::uint32_t>& list, const std::string& part) {
    for (std::uint32_t v : list) inside(v, part);
  };
  inside(rig.mouth.p0LeftCorner, "landmark P0");
  inside(rig.mouth.p1UpperLipTop, "landmark P1");
  inside(rig.mouth.p2LowerLipBottom, "landmark P2");
  inside(rig.mouth.p4RightCorner, "landmark P4");
  allInside(rig.mouth.upperInner, "the upper inner contour");
  allInside(rig.mouth.lowerInner, "the lower inner contour");
  allInside(rig.upperOuter, "the upper vermilion border");
  allInside(rig.lowerOuter, "the lower vermilion border");
  allInside(rig.upperLip, "the upper lip's tags");
  allInside(rig.lowerLip, "the lower lip's tags");
  for (const auto& m : rig.muscles) inside(m.headVertex, "muscle " + m.name);
  if (!(rig.mouthWidth > 0) || !std::isfinite(rig.mouthWidth))
    throw RigError("the mouth width must be a length above 0 (it is " + std::to_string(rig.mouthWidth) + ")");
  for (const glm::vec3& p : {rig.jawPivotLeft, rig.jawPivotRight, rig.mouth.p3Centre})
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw RigError("the jaw pivots and the mouth centre must be finite points");
}

}  // namespace kouxing::muscle
