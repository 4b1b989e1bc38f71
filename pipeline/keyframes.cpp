// Key frames and their sheet (pipeline/keyframes.h).
#include "pipeline/keyframes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "frontend/utterance.h"
#include "kouxing/error.h"
#include "muscle/measure.h"
#include "render/gl_context.h"
#include "render/text.h"
#include "visemes/assign.h"

namespace kouxing::pipeline {

std::vector<KeyFrame> keyFrames(const frontend::PhoneTrack& phones, const visemes::VisemeTable& table,
                                const coart::Options& options, const muscle::FaceModel& model) {
  const coart::Sampler sampler(visemes::assignVisemes(phones, table), table, options);
  const muscle::LipMeter meter(model);
  const auto rest = meter.measure(model.rest());
  std::vector<KeyFrame> keys;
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
    KeyFrame best;
    float bestScore = -1;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const auto m = meter.measure(model.deform(poses[i]));
      const float score = std::fabs(m.apertureMm - rest.apertureMm) + std::fabs(m.widthMm - rest.widthMm) +
                          std::fabs(m.protrusionUpperMm - rest.protrusionUpperMm);
      if (score > bestScore) bestScore = score, best.timeMs = times[i], best.controls = poses[i];
    }
    best.syllable = frontend::spokenPinyin(syl.spoken);
    for (const auto& p : phones.phones)
      if (p.syllable == static_cast<int>(s) && p.startMs <= best.timeMs && best.timeMs < p.endMs)
        best.phone = std::string(frontend::ipa(p.phone));
    keys.push_back(best);
  }
  return keys;
}

render::Image keyframeSheet(const std::vector<KeyFrame>& keys, const muscle::FaceModel& model, Picture picture,
                            std::vector<SheetRow> rows) {
  const long long sheetWidth = static_cast<long long>(picture.options.size.width) * static_cast<long long>(keys.size());
  if (keys.size() > kMaxSheetSyllables || sheetWidth > kMaxSheetWidth)
    throw Error(ErrorKind::Limit, "a sheet holds at most " + std::to_string(kMaxSheetSyllables) + " syllables and " +
                                      std::to_string(kMaxSheetWidth) + " px across");
  if (rows.empty()) {
    const auto posed = [&model](const KeyFrame& key) { return model.deform(key.controls); };
    rows = {{render::View::Front, posed, {}}, {render::View::Side, posed, {}}};
  }
  picture = framedOn(picture, model);
  std::optional<render::TextPainter> text;
  try {
    text.emplace();
  } catch (const render::NoFont& e) {
    throw Error(ErrorKind::Data, std::string(e.what()) + " (scripts/setup installs fonts-dejavu-core)");
  }
  const int w = picture.options.size.width, h = picture.options.size.height, label = std::max(44, h / 4);
  const int big = std::max(12, label * 2 / 5), small = std::max(10, label * 3 / 10);
  const bool notes = std::any_of(rows.begin(), rows.end(), [](const SheetRow& r) { return bool(r.note); });
  const int rowsHeight = h * static_cast<int>(rows.size());
  const std::array<std::uint8_t, 3> paper{255, 255, 255}, ink{30, 30, 30}, grey{110, 110, 110};
  render::Image sheet =
      render::blankImage(w * static_cast<int>(keys.size()), rowsHeight + label + (notes ? small + 6 : 0), paper);
  render::EglHeadlessContext context;
  render::Renderer renderer(model.rest(), &model.rig(), picture.subdivisionLevels);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const int x = w * static_cast<int>(k);
    int baseline = rowsHeight + big + small + 10;
    for (std::size_t r = 0; r < rows.size(); ++r) {
      renderer.update(rows[r].pose(keys[k]));
      picture.options.view = rows[r].view;
      render::paste(sheet, renderer.draw(picture.options), x, h * static_cast<int>(r));
    }
    text->draw(sheet, x + (w - text->measure(keys[k].syllable, big)) / 2, rowsHeight + big + 4, keys[k].syllable, big,
               ink);
    const std::string under = keys[k].phone + "  " + std::to_string(keys[k].timeMs) + " ms";
    text->draw(sheet, x + (w - text->measure(under, small)) / 2, baseline, under, small, grey);
    for (const SheetRow& row : rows)
      if (row.note) {
        baseline += small + 6;
        const std::string line = row.note(keys[k]);
        text->draw(sheet, x + (w - text->measure(line, small)) / 2, baseline, line, small, grey);
      }
  }
  return sheet;
}

}  // namespace kouxing::pipeline
