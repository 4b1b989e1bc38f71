// kouxing keyframes: a sheet like Zhou & Wang's (2008) figure 7: one column per syllable at its
// most characteristic frame (in the vowel, where the lips are least like rest), the front view above, the side view
// below, the syllable and the phone under each.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "cli/common.h"
#include "muscle/measure.h"
#include "render/gl_context.h"
#include "render/png.h"
#include "render/text.h"
#include "visemes/assign.h"

namespace kouxing::cli {

namespace {

// The largest key-frame sheet: 100 syllables (a long sentence or two), 16384 px across (what
// image viewers and browsers still open).
constexpr std::size_t kMaxSheetSyllables = 100;
constexpr long long kMaxSheetWidth = 16384;

const char* kKeyframesHelp =
    "usage: kouxing keyframes TEXT|- -o SHEET.png [--size WxH] [--frame mouth|face|head]\n"
    "                        [--background RRGGBB] [--coart METHOD] [--table F.yaml] [--jaw A] [--lips A]\n"
    "                        [--head HEAD.glb] [--rig RIG.yaml]\n"
    "       (or --syllables FILE / --textgrid FILE instead of TEXT; --rate S as for phones)\n"
    "\n"
    "Key frames of a sentence, as in the paper's figure 7: one column per syllable, at the moment\n"
    "in its vowel where the lips are least like rest (the largest sum of the changes in aperture,\n"
    "mouth width and upper-lip protrusion, in mm, sampled every 5 ms); the front view above the\n"
    "side view, the syllable (tone-numbered pinyin) and the phone at that moment with its time\n"
    "underneath. --size is one view's size (default 240x180); --frame mouth (default) frames\n"
    "the lips. `kouxing keyframes 中国科大 --rate 2` is the paper's figure. A sheet holds at most\n"
    "100 syllables and 16384 px across.\n";

}  // namespace

int cmdKeyframes(const Args& a) {
  if (a.help) return std::cout << kKeyframesHelp, 0;
  const auto out = option(a, "-o");
  if (!out) throw UsageError("keyframes needs -o SHEET.png");
  requirePng(*out);
  if (option(a, "--view")) throw UsageError("keyframes always shows the front view above the side view");
  Args withSize = a;
  if (!option(a, "--size")) withSize.options["--size"] = "240x180";
  pipeline::Picture picture = pictureOptions(withSize, "mouth");
  const auto options = coartOptions(a);
  const auto table = loadVisemeTable(a);
  const auto phones = voicedTrack(a);
  if (phones.syllables.empty()) throw BadInput("keyframes: the input has no syllable");
  // A sheet is a column a syllable: a limit on both, said before any picture is drawn.
  const long long sheetWidth =
      static_cast<long long>(picture.options.size.width) * static_cast<long long>(phones.syllables.size());
  if (phones.syllables.size() > kMaxSheetSyllables || sheetWidth > kMaxSheetWidth)
    throw BadInput("keyframes: a sheet holds at most " + std::to_string(kMaxSheetSyllables) + " syllables and " +
                   std::to_string(kMaxSheetWidth) + " px across; the input has " +
                   std::to_string(phones.syllables.size()) + " syllables (" + std::to_string(sheetWidth) +
                   " px at --size " + std::to_string(picture.options.size.width) + "x" +
                   std::to_string(picture.options.size.height) + "): split the text or make --size smaller");
  const coart::Sampler sampler(visemes::assignVisemes(phones, table), table, options);
  const muscle::FaceModel model = loadFaceModel(a);
  const muscle::LipMeter meter(model);
  const auto rest = meter.measure(model.rest());
  picture = framedOn(picture, model);
  std::optional<render::TextPainter> text;
  try {
    text.emplace();
  } catch (const render::NoFont& e) {
    throw BadInput(std::string("keyframes: ") + e.what() + " (scripts/setup installs fonts-dejavu-core)");
  }

  // each syllable's most characteristic moment
  struct Key {
    int timeMs = 0;
    muscle::Controls controls{};
    std::string syllable, phone;
  };
  std::vector<Key> keys;
  for (std::size_t s = 0; s < phones.syllables.size(); ++s) {
    // the nucleus (where the syllable's vowel shows; the consonants carry their neighbours'
    // shapes), or the whole syllable when it has none (m, n, ng)
    const auto& syl = phones.syllables[s];
    int from = syl.endMs, to = syl.startMs;
    for (const auto& p : phones.phones)
      if (p.syllable == static_cast<int>(s) && p.role == frontend::PhoneRole::Nucleus)
        from = std::min(from, p.startMs), to = std::max(to, p.endMs);
    if (from >= to) from = syl.startMs, to = syl.endMs;
    std::vector<int> times;
    for (int t = from; t < to; t += 5) times.push_back(t);
    if (times.empty()) times.push_back(from);
    const auto poses = sampler.at(times);
    Key best;
    float bestScore = -1;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const auto m = meter.measure(model.deform(poses[i]));
      const float score = std::fabs(m.apertureMm - rest.apertureMm) + std::fabs(m.widthMm - rest.widthMm) +
                          std::fabs(m.protrusionUpperMm - rest.protrusionUpperMm);
      if (score > bestScore) bestScore = score, best.timeMs = times[i], best.controls = poses[i];
    }
    frontend::Syllable written = syl.spoken.syllable;
    best.syllable = frontend::toNumbered(written);
    for (const auto& p : phones.phones)
      if (p.syllable == static_cast<int>(s) && p.startMs <= best.timeMs && best.timeMs < p.endMs)
        best.phone = std::string(frontend::ipa(p.phone));
    keys.push_back(best);
  }

  const int w = picture.options.size.width, h = picture.options.size.height, label = std::max(44, h / 4);
  const std::array<std::uint8_t, 3> paper{255, 255, 255}, ink{30, 30, 30}, grey{110, 110, 110};
  render::Image sheet = render::blankImage(w * static_cast<int>(keys.size()), 2 * h + label, paper);
  render::EglHeadlessContext context;
  render::Renderer renderer(model.rest(), &model.rig(), picture.subdivisionLevels);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    renderer.update(model.deform(keys[k].controls));
    const int x = w * static_cast<int>(k);
    picture.options.view = render::View::Front;
    render::paste(sheet, renderer.draw(picture.options), x, 0);
    picture.options.view = render::View::Side;
    render::paste(sheet, renderer.draw(picture.options), x, h);
    const int big = std::max(12, label * 2 / 5), small = std::max(10, label * 3 / 10);
    text->draw(sheet, x + (w - text->measure(keys[k].syllable, big)) / 2, 2 * h + big + 4, keys[k].syllable, big, ink);
    const std::string under = keys[k].phone + "  " + std::to_string(keys[k].timeMs) + " ms";
    text->draw(sheet, x + (w - text->measure(under, small)) / 2, 2 * h + big + small + 10, under, small, grey);
  }
  emit(out, render::encodePng(sheet));
  std::cerr << "kouxing: " << shown(*out) << ": " << keys.size() << " key frames\n";
  return 0;
}

}  // namespace kouxing::cli
