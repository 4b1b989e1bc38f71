// The face beyond speech: lids, eyes, brows and neck on both heads (muscle/eyes.h), and the alive
// layer that drives them (alive/).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "alive/animate.h"
#include "alive/prosody.h"
#include "alive/table.h"
#include "coart/blend.h"
#include "muscle/landmarks.h"
#include "test_data.h"
#include "visemes/assign.h"

using namespace kouxing;
using muscle::Control;

namespace {

muscle::Controls with(std::initializer_list<std::pair<Control, float>> values) {
  muscle::Controls c{};
  for (auto [k, v] : values) c[static_cast<int>(k)] = v;
  return c;
}

// The default head scaled per axis (as tools/headprep --reshape makes the rig tests' second head),
// its rig derived from the scaled skin with the same mouth landmarks.
const muscle::FaceModel& reshapedModel() {
  static const muscle::FaceModel model = [] {
    const auto& base = test::faceModel();
    muscle::Head head = base.rest();
    const glm::vec3 scale(1.25f, 1.1f, 1.15f);
    for (const auto& part : muscle::kHeadParts) {
      muscle::Mesh& m = head.*part.member;
      for (auto& p : m.positions) p *= scale;
      if (!m.positions.empty()) muscle::computeNormals(m);
    }
    muscle::MouthLandmarks mouth = base.rig().mouth;
    mouth.p3Centre *= scale;
    return muscle::FaceModel(head, muscle::deriveRig(head.skin, mouth));
  }();
  return model;
}

const muscle::FaceModel& head(int which) { return which == 0 ? test::faceModel() : reshapedModel(); }

// The eyeball's vertices that a camera along `toCamera` sees at rest (nothing of the skin in front).
std::vector<std::uint32_t> seenEyeVertices(const muscle::FaceModel& m, const glm::vec3& toCamera) {
  const muscle::Head& rest = m.rest();
  std::vector<std::uint32_t> seen;
  for (std::uint32_t v = 0; v < rest.eyes.positions.size(); ++v) {
    const glm::vec3 p = rest.eyes.positions[v] + toCamera * 1e-5f;
    if (glm::dot(rest.eyes.normals[v], toCamera) < 0.2f) continue;
    if (!muscle::rayHitsMesh(rest.skin, p, toCamera)) seen.push_back(v);
  }
  return seen;
}

}  // namespace

TEST(Lids, BothHeadsHaveTheirEyesAndLidsFound) {
  for (int h = 0; h < 2; ++h) {
    const auto& region = head(h).eyeRegion();
    ASSERT_TRUE(region.found()) << "head " << h;
    for (const auto& eye : region.eyes) {
      EXPECT_GT(eye.radius, 0.008f);
      EXPECT_GE(eye.columnX.size(), 10u);
    }
    EXPECT_GT(region.lids.size(), 100u);
  }
}

// Closed lids cover the eyeball: every point of the eye a camera saw at rest, front or side, is
// behind the skin at blink 1 (a ray from it toward the camera meets the lid).
TEST(Lids, ClosedLidsCoverTheEyeballFromFrontAndSide) {
  for (int h = 0; h < 2; ++h) {
    const auto& m = head(h);
    const muscle::Head closed = m.deform(with({{Control::BlinkL, 1}, {Control::BlinkR, 1}}));
    for (const glm::vec3 toCamera : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 0, 0.15f))}) {
      const auto seen = seenEyeVertices(m, toCamera);
      ASSERT_GT(seen.size(), 20u) << "head " << h;
      std::size_t uncovered = 0;
      for (auto v : seen)
        uncovered += !muscle::rayHitsMesh(closed.skin, closed.eyes.positions[v] + toCamera * 1e-5f, toCamera);
      EXPECT_EQ(uncovered, 0u) << "head " << h << ": " << uncovered << " of " << seen.size()
                               << " eye points still seen along (" << toCamera.x << ", " << toCamera.z << ")";
    }
  }
}

// No eyeball through the lid: the lid's skin that lay outside the eye at rest stays outside its
// surface at every stage of a blink, looking up and down too.
TEST(Lids, NoLidGoesIntoTheEyeball) {
  for (int h = 0; h < 2; ++h) {
    const auto& m = head(h);
    const auto& region = m.eyeRegion();
    for (float blink : {0.25f, 0.5f, 0.75f, 1.0f})
      for (float pitch : {-1.0f, 0.0f, 1.0f}) {
        const auto posed =
            m.deform(with({{Control::BlinkL, blink}, {Control::BlinkR, blink}, {Control::EyePitch, pitch}}));
        for (const auto& lid : region.lids) {
          if (!lid.clears) continue;
          const auto& eye = region.eyes[lid.eye];
          // the eye as posed: turned for the pitch (about its centre), so measure in its turned frame
          muscle::Mesh eyeball = eye.surface;
          eyeball.positions = posed.eyes.positions;
          const glm::vec3 d = posed.skin.positions[lid.vertex] - eye.centre;
          const float surface = muscle::farthestRayHit(eyeball, eye.centre, glm::normalize(d));
          EXPECT_GE(glm::length(d), surface - 0.0002f)
              << "head " << h << " lid vertex " << lid.vertex << " at blink " << blink << " pitch " << pitch;
        }
      }
  }
}

TEST(Lids, ZeroMovesNothingAndLeftMirrorsRight) {
  const auto& m = test::faceModel();
  const auto rest = m.deform({});
  EXPECT_EQ(rest.skin.positions, m.rest().skin.positions);
  EXPECT_EQ(rest.eyes.positions, m.rest().eyes.positions);
  const auto& P = m.rest().skin.positions;
  for (auto [l, r] :
       {std::pair{Control::BlinkL, Control::BlinkR}, std::pair{Control::BrowRaiseL, Control::BrowRaiseR}}) {
    const auto left = m.deform(with({{l, 1}})).skin.positions, right = m.deform(with({{r, 1}})).skin.positions;
    std::size_t moved = 0, compared = 0;
    for (std::size_t v = 0; v < P.size(); ++v) {
      if (left[v] == P[v]) continue;
      ++moved;
      EXPECT_GT(P[v].x, 0.0f) << muscle::controlName(l) << " moved vertex " << v << " on the right";
      for (std::size_t w = 0; w < P.size(); ++w)
        if (glm::distance(P[w], glm::vec3(-P[v].x, P[v].y, P[v].z)) < 1e-6f) {
          const glm::vec3 dl = left[v] - P[v], dr = right[w] - P[w];
          EXPECT_LT(glm::distance(dl, glm::vec3(-dr.x, dr.y, dr.z)), 1e-5f) << muscle::controlName(l) << " " << v;
          ++compared;
          break;
        }
    }
    EXPECT_GT(moved, 30u) << muscle::controlName(l);
    EXPECT_GT(compared, moved / 2) << muscle::controlName(l);
  }
}

TEST(Brows, RaiseLiftsTheBrowAFewMillimetres) {
  const auto& m = test::faceModel();
  const auto raised = m.deform(with({{Control::BrowRaiseL, 1}})).skin.positions;
  float most = 0;
  for (std::size_t v = 0; v < raised.size(); ++v) most = std::max(most, raised[v].y - m.rest().skin.positions[v].y);
  EXPECT_GT(most, 0.003f);
  EXPECT_LT(most, 0.008f);
}

TEST(Eyes, TurnAboutTheirCentres) {
  const auto& m = test::faceModel();
  const auto& eye = m.eyeRegion().eyes[0];
  const auto turned = m.deform(with({{Control::EyeYaw, 0.5f}, {Control::EyePitch, 0.2f}})).eyes.positions;
  for (auto v : eye.vertices)
    EXPECT_NEAR(glm::distance(turned[v], eye.centre), glm::distance(m.rest().eyes.positions[v], eye.centre), 1e-5f);
  // the front of the eye turns 15° toward the face's left and 6° up
  std::uint32_t front = eye.vertices.front();
  for (auto v : eye.vertices)
    if (m.rest().eyes.positions[v].z > m.rest().eyes.positions[front].z) front = v;
  const glm::vec3 d = glm::normalize(turned[front] - eye.centre),
                  d0 = glm::normalize(m.rest().eyes.positions[front] - eye.centre);
  const float yaw = std::atan2(d.x, d.z) - std::atan2(d0.x, d0.z);
  EXPECT_NEAR(yaw * 180 / std::numbers::pi_v<float>, 15.0f, 1.5f);
  EXPECT_GT(d.y, d0.y);
}

// The head turns on its neck and the cut stays where it is: no pose opens it.
TEST(Neck, TheHeadTurnsAndTheCutStays) {
  const auto& m = test::faceModel();
  const auto& rest = m.rest().skin.positions;
  float cut = 1e9f;
  for (const auto& p : rest) cut = std::min(cut, p.y);
  const auto posed = m.pose(with({{Control::HeadPitch, 1}, {Control::HeadYaw, -1}, {Control::HeadRoll, 1}}));
  for (std::size_t v = 0; v < rest.size(); ++v)
    if (rest[v].y < cut + 1e-4f) {
      EXPECT_EQ(posed.skin.positions[v], rest[v]) << v;
    }
  // deform leaves it out (the head's own frame, for measures and exports); pose turns the nose
  EXPECT_EQ(m.deform(with({{Control::HeadYaw, 1}})).skin.positions, rest);
  const auto turned = m.pose(with({{Control::HeadYaw, 0.5f}}));
  std::uint32_t nose = 0;
  for (std::uint32_t v = 0; v < rest.size(); ++v)
    if (rest[v].z > rest[nose].z) nose = v;
  const glm::vec3 a = rest[nose] - m.neck().pivot, b = turned.skin.positions[nose] - m.neck().pivot;
  EXPECT_NEAR((std::atan2(b.x, b.z) - std::atan2(a.x, a.z)) * 180 / std::numbers::pi_v<float>, 10.0f, 0.5f);
}

// --- the alive layer ------------------------------------------------------------------------------

namespace {

const alive::AliveTable& aliveTable() {
  static const alive::AliveTable table =
      alive::parseAliveTable(test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/alive.yaml"));
  return table;
}

struct Sentence {
  frontend::PhoneTrack track;
  coart::ControlCurves speech;
};

Sentence sentence(const std::string& text) {
  Sentence s;
  s.track = frontend::timePhones(test::frontend().analyse(text), test::durations(), 4.5);
  s.speech = coart::sampleCurves(visemes::assignVisemes(s.track, test::visemeTable()), test::visemeTable(), {});
  return s;
}

const std::string kLong =
    "我们是中国科学技术大学的学生。今天下午在图书馆里一起学习普通话的发音，大家都觉得很有意思。"
    "明天早上八点半，我们去北京博物馆参观，然后在附近的饭馆吃午饭。你觉得怎么样？"
    "爸爸妈妈每个周末都去公园散步，边走边聊天，看看花，听听鸟叫。"
    "图书馆旁边有一家面包店，面包又便宜又好吃，每天排队的人很多。"
    "学习一门语言需要耐心，多听多说多练习，慢慢就会进步。"
    "冬天快到了，北方已经开始下雪，南方还是比较暖和。"
    "我妹妹喜欢画画，她画的猫和狗都很可爱，朋友们都想买她的画。"
    "请你帮我把这本书带给王老师，谢谢你！";

}  // namespace

TEST(Alive, NoBlinkOverlapsABilabialClosure) {
  for (const std::string& text : {kLong, std::string("爸爸妈妈买面包。"), std::string("不怕慢，只怕站。")})
    for (std::uint64_t seed : {1u, 2u, 3u, 17u, 99u}) {
      const Sentence s = sentence(text);
      alive::Options o;
      o.seed = seed;
      const auto prosody = alive::prosodyFromTrack(s.track, s.speech.fps, s.speech.frames.size());
      const auto motion = alive::plan(s.track, s.speech, prosody, aliveTable(), o);
      const auto curves = alive::animate(s.speech, motion, s.track, prosody, aliveTable(), o);
      std::size_t closures = 0;
      for (std::size_t k = 0; k < curves.frames.size(); ++k) {
        const bool closed = curves.frames[k][static_cast<int>(Control::LipClose)] > alive::kClosureFrameValue;
        closures += closed;
        if (closed) {
          EXPECT_EQ(curves.frames[k][static_cast<int>(Control::BlinkL)], 0.0f)
              << "seed " << seed << ": a blink at " << curves.timesMs[k] << " ms over a bilabial closure";
        }
      }
      EXPECT_GT(closures, 0u);
    }
}

TEST(Alive, BlinksAtASpeakersRateAndShape) {
  const Sentence s = sentence(kLong);
  const auto prosody = alive::prosodyFromTrack(s.track, s.speech.fps, s.speech.frames.size());
  const auto motion = alive::plan(s.track, s.speech, prosody, aliveTable(), {});
  const double minutes = s.track.durationMs() / 60000.0;
  const double rate = double(motion.blinks.size()) / minutes;
  EXPECT_GT(rate, 10) << motion.blinks.size() << " blinks in " << minutes << " min";
  EXPECT_LT(rate, 30);
  std::size_t inPause = 0;
  for (const auto& b : motion.blinks) {
    EXPECT_LT(b.closedMs - b.startMs, b.endMs - b.openingMs) << "closing faster than opening";
    EXPECT_GE(b.endMs - b.startMs, 100);
    EXPECT_LE(b.endMs - b.startMs, 450);
    inPause += b.inPause;
  }
  EXPECT_GT(inPause * 3, motion.blinks.size()) << "a third or more of the blinks in pauses";
  // each blink shows closed on at least one frame
  const auto curves = alive::animate(s.speech, motion, s.track, prosody, aliveTable(), {});
  for (const auto& b : motion.blinks) {
    bool closed = false;
    for (std::size_t k = 0; k < curves.frames.size(); ++k)
      closed = closed || (curves.timesMs[k] >= b.startMs && curves.timesMs[k] <= b.endMs &&
                          curves.frames[k][static_cast<int>(Control::BlinkL)] == 1.0f);
    EXPECT_TRUE(closed) << "the blink at " << b.startMs << " ms never shows closed";
  }
}

TEST(Alive, SameSeedSameCurvesOtherSeedOthers) {
  const Sentence s = sentence(kLong);
  const auto prosody = alive::prosodyFromTrack(s.track, s.speech.fps, s.speech.frames.size());
  auto run = [&](std::uint64_t seed) {
    alive::Options o;
    o.seed = seed;
    return alive::animate(s.speech, alive::plan(s.track, s.speech, prosody, aliveTable(), o), s.track, prosody,
                          aliveTable(), o)
        .frames;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  // speech is untouched
  const auto lively = run(7);
  for (std::size_t k = 0; k < lively.size(); ++k)
    for (int c = 0; c < muscle::kSpeechControlCount; ++c) ASSERT_EQ(lively[k][c], s.speech.frames[k][c]);
}

TEST(Alive, EachPartCanBeOff) {
  const Sentence s = sentence(kLong);
  const auto prosody = alive::prosodyFromTrack(s.track, s.speech.fps, s.speech.frames.size());
  alive::Options o;
  o.blink = false;
  o.head = false;
  const auto curves = alive::animate(s.speech, alive::plan(s.track, s.speech, prosody, aliveTable(), o), s.track,
                                     prosody, aliveTable(), o);
  float eyes = 0;
  for (const auto& f : curves.frames) {
    EXPECT_EQ(f[static_cast<int>(Control::BlinkL)], 0.0f);
    EXPECT_EQ(f[static_cast<int>(Control::HeadPitch)], 0.0f);
    EXPECT_EQ(f[static_cast<int>(Control::HeadYaw)], 0.0f);
    eyes = std::max(eyes, std::fabs(f[static_cast<int>(Control::EyeYaw)]));
  }
  EXPECT_GT(eyes, 0.0f) << "gaze stays on";
}

// The head moves a few degrees in speech and holds still in the silence after it.
TEST(Alive, HeadMovesAFewDegreesAndRestsAfterSpeech) {
  const Sentence s = sentence(kLong);
  const auto prosody = alive::prosodyFromTrack(s.track, s.speech.fps, s.speech.frames.size());
  const auto curves = alive::animate(s.speech, alive::plan(s.track, s.speech, prosody, aliveTable(), {}), s.track,
                                     prosody, aliveTable(), {});
  float most = 0;
  for (const auto& f : curves.frames)
    for (Control c : {Control::HeadPitch, Control::HeadYaw, Control::HeadRoll})
      most = std::max(most, std::fabs(f[static_cast<int>(c)]) * muscle::kHeadDegreesAtOne);
  EXPECT_GT(most, 1.5f);
  EXPECT_LT(most, 10.0f);
  // its speed (degrees a second, all three axes) in speech, and in the last 150 ms of the silence after it
  auto speed = [&](std::size_t k) {
    float s2 = 0;
    for (Control c : {Control::HeadPitch, Control::HeadYaw, Control::HeadRoll}) {
      const float d = (curves.frames[k][static_cast<int>(c)] - curves.frames[k - 1][static_cast<int>(c)]) *
                      muscle::kHeadDegreesAtOne * float(curves.fps);
      s2 += d * d;
    }
    return std::sqrt(s2);
  };
  double inSpeech = 0;
  int speechFrames = 0;
  for (std::size_t k = 1; k < curves.frames.size(); ++k)
    if (curves.timesMs[k] > 300 && curves.timesMs[k] < s.track.durationMs() - 400) inSpeech += speed(k), ++speechFrames;
  const float atEnd = speed(curves.frames.size() - 1);
  EXPECT_LT(atEnd, 0.25 * inSpeech / speechFrames) << "the head still moves after the last word";
}

TEST(Prosody, YinFindsThePitchOfAPulseTrain) {
  const int rate = 22050;
  std::vector<std::int16_t> samples(rate);  // 1 s of a 150 Hz glottal-like pulse train
  for (int i = 0; i < rate; ++i) {
    const double phase = std::fmod(i * 150.0 / rate, 1.0);
    samples[i] = static_cast<std::int16_t>(8000 * std::exp(-phase * 8) * std::sin(2 * std::numbers::pi * 3 * phase));
  }
  const auto p = alive::prosodyFromAudio(samples, rate, 0, 30, 30);
  int voiced = 0;
  for (std::size_t k = 2; k + 2 < p.f0Hz.size(); ++k) {
    EXPECT_NEAR(p.f0Hz[k], 150.0f, 1.5f) << k;
    voiced += p.f0Hz[k] > 0;
  }
  EXPECT_GT(voiced, 20);
  EXPECT_GT(p.energyDb[10], -40.0f);
  EXPECT_EQ(alive::prosodyFromAudio(std::vector<std::int16_t>(rate, 0), rate, 0, 30, 30).f0Hz[10], 0.0f)
      << "silence is unvoiced";
}

TEST(AliveTable, BadFieldsAreNamedAtTheirPlace) {
  const std::string good = test::readFile(std::string(KOUXING_SOURCE_DIR) + "/assets/alive.yaml");
  auto fails = [&](const std::string& text, const std::string& what, int line) {
    try {
      alive::parseAliveTable(text);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const alive::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      if (line) {
        EXPECT_EQ(e.line(), line) << e.what();
      }
    }
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  auto lineOf = [&](const std::string& text) {
    return 1 + static_cast<int>(
                   std::count(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.find(text)), '\n'));
  };
  fails(replaced("per_minute: 18", "per_minute: 500"), "blink.per_minute must be from 0 to 120",
        lineOf("per_minute: 18"));
  fails(replaced("nod_ms: 420", "nod_ms: fast"), "head.nod_ms must be a number", lineOf("nod_ms: 420"));
  fails(replaced("raise_ms: 500", "raise_ms: 500\n  wink: 1"), "unknown field 'wink'", 0);
  fails(replaced("gaze:", "gaze: 3\nold_gaze:"), "unknown group", 0);
  fails("", "empty", 0);
  EXPECT_NO_THROW(alive::parseAliveTable(good));
}
