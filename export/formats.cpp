// Exchange formats (export/formats.h). Layouts: Epic Games, Live Link Face's recorded CSV;
// NVIDIA Omniverse Audio2Face, its blend shape weight export; VRM Consortium, VRM 1.0
// expressions (VRMC_vrm); met4citizen/TalkingHead's README, speakAudio.
#include "export/formats.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "support/json.h"
#include "support/numbers.h"
#include "visemes/standards.h"

namespace kouxing::exporting {

namespace {

// Weights are written to four decimals: finer than any player shows, and a file a quarter the
// size of full floats.
float rounded(float w) { return std::round(w * 1e4f) / 1e4f; }

std::string pascal(std::string_view name) {
  std::string s(name);
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// Where each of Epic's columns is in Apple's order.
std::vector<std::size_t> epicOrder() {
  const auto& apple = visemes::arkitShapeNames();
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < apple.size(); ++k) order.push_back(k);
  const auto index = [&](std::string_view name) {
    for (std::size_t k = 0; k < apple.size(); ++k)
      if (apple[k] == name) return k;
    return apple.size();
  };
  // Apple: jawForward, jawLeft, jawRight; Epic: JawForward, JawRight, JawLeft (and the same
  // for mouthLeft, mouthRight after mouthPucker).
  std::swap(order[index("jawLeft")], order[index("jawRight")]);
  std::swap(order[index("mouthLeft")], order[index("mouthRight")]);
  return order;
}

constexpr const char* kRotations[] = {"HeadYaw",     "HeadPitch",   "HeadRoll",      "LeftEyeYaw",  "LeftEyePitch",
                                      "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll"};

support::Json weightsArray(const std::vector<float>& frame) {
  support::Json row = support::Json::array();
  for (float w : frame) row.push_back(rounded(w));
  return row;
}

}  // namespace

// (formats.h; from integers, so that no locale changes the decimal point)
std::string fourDecimals(float v) {
  const long long tenThousandths = std::llround(static_cast<double>(v) * 1e4);
  if (tenThousandths == 0) return "0";
  const unsigned long long magnitude =
      static_cast<unsigned long long>(tenThousandths < 0 ? -tenThousandths : tenThousandths);
  std::string text = (tenThousandths < 0 ? "-" : "") + std::to_string(magnitude / 10000);
  std::string fraction = std::to_string(magnitude % 10000);
  fraction.insert(0, 4 - fraction.size(), '0');
  while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
  if (!fraction.empty()) text += "." + fraction;
  return text;
}

// OVRLipSync names its last vowels ih, oh, ou; TalkingHead (and Ready Player Me's morphs,
// viseme_I …) I, O, U.
std::string talkingHeadCode(std::string_view oculus) {
  if (oculus == "ih") return "I";
  if (oculus == "oh") return "O";
  if (oculus == "ou") return "U";
  return std::string(oculus);
}

std::string liveLinkFaceHeader() {
  std::string header = "Timecode,BlendShapeCount";
  for (std::size_t k : epicOrder()) header += "," + pascal(visemes::arkitShapeNames()[k]);
  for (const char* r : kRotations) header += std::string(",") + r;
  return header;
}

Rotations liveLinkRotations(const muscle::Controls& c) {
  using muscle::Control;
  auto at = [&](Control k) { return c[static_cast<int>(k)]; };
  const float headYaw = at(Control::HeadYaw) * muscle::kHeadRadiansAtOne;
  const float headPitch = -at(Control::HeadPitch) * muscle::kHeadRadiansAtOne;  // kouxing's + nods down
  const float headRoll = at(Control::HeadRoll) * muscle::kHeadRadiansAtOne;
  const float eyeYaw = at(Control::EyeYaw) * muscle::kGazeRadiansAtOne;
  const float eyePitch = at(Control::EyePitch) * muscle::kGazeRadiansAtOne;
  return {headYaw, headPitch, headRoll, eyeYaw, eyePitch, 0, eyeYaw, eyePitch, 0};
}

std::string liveLinkFaceCsv(const WeightFrames& arkit, const std::vector<Rotations>& rotations) {
  std::string out = liveLinkFaceHeader() + "\n";
  const auto order = epicOrder();
  const int columns = static_cast<int>(order.size() + std::size(kRotations));
  for (std::size_t f = 0; f < arkit.frames.size(); ++f) {
    const long long second = static_cast<long long>(f) / arkit.fps;
    const long long frame = static_cast<long long>(f) % arkit.fps;
    char timecode[48];
    std::snprintf(timecode, sizeof timecode, "%02lld:%02lld:%02lld:%02lld.000", second / 3600, second / 60 % 60,
                  second % 60, frame);
    out += timecode;
    out += "," + std::to_string(columns);
    for (std::size_t k : order) out += "," + fourDecimals(arkit.frames[f][k]);
    for (std::size_t r = 0; r < std::size(kRotations); ++r)
      out += f < rotations.size() ? "," + fourDecimals(rotations[f][r]) : std::string(",0");
    out += "\n";
  }
  return out;
}

std::string audio2FaceJson(const WeightFrames& weights, std::string_view trackPath) {
  support::Json doc;
  doc["exportFps"] = weights.fps;
  doc["trackPath"] = std::string(trackPath);
  doc["numPoses"] = weights.names.size();
  doc["numFrames"] = weights.frames.size();
  support::Json names = support::Json::array();
  for (auto n : weights.names) names.push_back(std::string(n));
  doc["facsNames"] = names;
  support::Json matrix = support::Json::array();
  for (const auto& frame : weights.frames) matrix.push_back(weightsArray(frame));
  doc["weightMat"] = matrix;
  return support::writeJson(doc);
}

std::string vrmExpressionsJson(const WeightFrames& vrm) {
  support::Json doc;
  doc["format"] = "kouxing VRM 1.0 expressions";
  doc["fps"] = vrm.fps;
  support::Json names = support::Json::array();
  for (auto n : vrm.names) names.push_back(std::string(n));
  doc["expressions"] = names;
  support::Json frames = support::Json::array();
  for (std::size_t f = 0; f < vrm.frames.size(); ++f) {
    support::Json row;
    row["t"] = static_cast<float>(static_cast<double>(f) / vrm.fps);
    row["weights"] = weightsArray(vrm.frames[f]);
    frames.push_back(row);
  }
  doc["frames"] = frames;
  return support::writeJson(doc);
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t k = 0; k < bytes.size(); k += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - k);
    std::uint32_t v = 0;
    for (std::size_t j = 0; j < 3; ++j) v = v << 8 | (j < n ? static_cast<unsigned char>(bytes[k + j]) : 0u);
    for (std::size_t j = 0; j < 4; ++j) out += j <= n ? kDigits[(v >> (18 - 6 * j)) & 63] : '=';
  }
  return out;
}

void addTalkingHeadWords(support::Json& doc, const frontend::PhoneTrack& track, int fromMs, int toMs) {
  support::Json words = support::Json::array(), wtimes = support::Json::array(), wdurations = support::Json::array();
  for (const auto& s : track.syllables) {
    if (s.startMs < fromMs || s.startMs >= toMs) continue;
    words.push_back(s.spoken.text);
    wtimes.push_back(s.startMs);
    wdurations.push_back(s.endMs - s.startMs);
  }
  doc["words"] = words;
  doc["wtimes"] = wtimes;
  doc["wdurations"] = wdurations;
}

void addTalkingHeadVisemes(support::Json& doc, const visemes::VisemeTrack& visemeTrack, int fromMs, int toMs) {
  support::Json codes = support::Json::array(), vtimes = support::Json::array(), vdurations = support::Json::array();
  for (const auto& v : visemeTrack) {
    if (v.viseme == visemes::VisemeClass::SIL) continue;  // silence is where no viseme is
    if (v.startMs < fromMs || v.startMs >= toMs) continue;
    codes.push_back(talkingHeadCode(visemes::oculusViseme(v.viseme)));
    vtimes.push_back(v.startMs);
    vdurations.push_back(v.endMs - v.startMs);
  }
  doc["visemes"] = codes;
  doc["vtimes"] = vtimes;
  doc["vdurations"] = vdurations;
}

std::string talkingHeadJson(const frontend::PhoneTrack& track, const visemes::VisemeTrack& visemeTrack,
                            std::string_view pcm16, int sampleRate, const WeightFrames& arkit,
                            TalkingHeadLipSync lipSync) {
  support::Json doc;
  doc["sampleRate"] = sampleRate;
  doc["audio"] = base64(pcm16);
  constexpr int kAll = std::numeric_limits<int>::max();
  addTalkingHeadWords(doc, track, 0, kAll);
  addTalkingHeadVisemes(doc, visemeTrack, 0, lipSync == TalkingHeadLipSync::Visemes ? kAll : 0);
  if (lipSync != TalkingHeadLipSync::Anim) return support::writeJson(doc);
  support::Json anim;
  anim["name"] = "kouxing";
  support::Json dt = support::Json::array();
  // TalkingHead puts the k-th value at the sum of the first k + 1 durations: a first duration of
  // 0 puts frame 0 at time 0, each next one a frame later.
  for (std::size_t f = 0; f < arkit.frames.size(); ++f)
    dt.push_back(f == 0 ? 0.0f : static_cast<float>(1000.0 / arkit.fps));
  anim["dt"] = dt;
  support::Json vs = support::Json::object();
  for (std::size_t k = 0; k < arkit.names.size(); ++k) {
    support::Json series = support::Json::array();
    bool moves = false;
    for (const auto& frame : arkit.frames) {
      series.push_back(rounded(frame[k]));
      moves = moves || rounded(frame[k]) != 0;
    }
    if (moves) vs[std::string(arkit.names[k])] = series;
  }
  anim["vs"] = vs;
  doc["anim"] = anim;
  return support::writeJson(doc);
}

}  // namespace kouxing::exporting
