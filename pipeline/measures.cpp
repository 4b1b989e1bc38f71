// Measures of a sentence beyond the lips' sizes (pipeline/measures.h).
#include "pipeline/measures.h"

#include <cmath>

#include "muscle/measure.h"
#include "support/numbers.h"
#include "visemes/assign.h"

namespace kouxing::pipeline {

using support::fixed3;

std::vector<std::string> sustainedShares(const frontend::PhoneTrack& phones, const visemes::VisemeTrack& track,
                                         const visemes::VisemeTable& table, const std::vector<muscle::Controls>& frames,
                                         const muscle::FaceModel& model, const frontend::DurationModel& durations,
                                         const coart::Options& options) {
  const muscle::LipMeter meter(model);
  using visemes::VisemeClass;
  const muscle::LipMeasures rest = meter.measure(model.deform({}));
  std::vector<std::string> out(track.size());
  for (std::size_t i = 0; i < track.size(); ++i) {
    const auto& s = track[i];
    const bool aperture = s.viseme == VisemeClass::A;
    const bool width = s.viseme == VisemeClass::U || s.viseme == VisemeClass::UE || s.viseme == VisemeClass::I ||
                       s.viseme == VisemeClass::O;
    if ((!aperture && !width) || s.syllable < 0 || i >= phones.phones.size() ||
        phones.phones[i].role != frontend::PhoneRole::Nucleus)
      continue;
    frontend::Utterance alone;
    alone.syllables.push_back(phones.syllables[static_cast<std::size_t>(s.syllable)].spoken);
    alone.syllables.back().pauseAfter = frontend::Pause::None;
    const auto slowTrack = visemes::assignVisemes(frontend::timePhones(alone, durations, 2.0), table);
    int centre = -1;
    for (const auto& t : slowTrack)
      if (t.phone == s.phone && t.syllable == 0) centre = (t.startMs + t.endMs) / 2;
    if (centre < 0) continue;
    const auto sustained = meter.measure(model.deform(coart::evaluate(slowTrack, table, options, centre)));
    const auto now = meter.measure(model.deform(frames[i]));
    const float from = aperture ? rest.apertureMm : rest.widthMm,
                to = aperture ? sustained.apertureMm : sustained.widthMm;
    const float value = aperture ? now.apertureMm : now.widthMm;
    if (std::fabs(to - from) < 0.1f) continue;
    out[i] = fixed3((value - from) / (to - from));
  }
  return out;
}

}  // namespace kouxing::pipeline
