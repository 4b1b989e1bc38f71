// Lip targets posed and fitted (pipeline/calibration.h).
#include "pipeline/calibration.h"

#include <cmath>
#include <cstdio>

#include "coart/blend.h"
#include "frontend/errors.h"
#include "kouxing/error.h"
#include "support/numbers.h"
#include "visemes/assign.h"

namespace kouxing::pipeline {

std::vector<muscle::TargetPose> targetPoses(const muscle::LipTargets& targets, const visemes::VisemeTable& table,
                                            const frontend::Frontend& frontend,
                                            const frontend::DurationModel& durations, const std::string& targetsName) {
  auto fail = [&](const std::pair<int, int>& place, const std::string& message) {
    return Error(ErrorKind::Input, message, targetsName, place.first, place.second);
  };
  std::vector<muscle::TargetPose> poses;
  for (const auto& t : targets.targets) {
    muscle::TargetPose pose;
    if (!t.syllable.empty()) {
      frontend::PhoneTrack phones;
      try {
        phones = frontend::timePhones(frontend.analyse(t.syllable), durations, targets.rate);
      } catch (const InputError& e) {
        throw fail(t.syllablePlace, "target " + t.name + ": syllable '" + t.syllable + "': " + e.message());
      }
      const coart::Sampler sampler(visemes::assignVisemes(phones, table), table, coart::Options{});
      // the controls at the centre of the first phone of that name
      auto centreOf = [&](const std::string& ipa, const std::pair<int, int>& place) {
        for (const auto& p : phones.phones)
          if (frontend::ipa(p.phone) == ipa) return sampler.at((p.startMs + p.endMs) / 2);
        std::string has;
        for (const auto& p : phones.phones)
          if (p.syllable >= 0) has += (has.empty() ? "" : " ") + std::string(frontend::ipa(p.phone));
        throw fail(place,
                   "target " + t.name + ": '" + t.syllable + "' has no phone '" + ipa + "' (its phones: " + has + ")");
      };
      pose.controls = centreOf(t.phone, t.phonePlace);
      if (!t.referencePhone.empty()) pose.reference = centreOf(t.referencePhone, t.referencePlace);
    }
    poses.push_back(pose);
  }
  return poses;
}

using support::fixed3;

std::string calibrationSource(const std::string& targets, const std::string& table, float rate) {
  return "kouxing rig --calibrate against " + targets + " with " + table + " at " + support::shortest(rate) +
         " syllables/s";
}

muscle::FaceRig calibrateRig(const muscle::Head& head, const muscle::FaceRig& rig, const muscle::LipTargets& targets,
                             const std::vector<muscle::TargetPose>& poses, const std::string& source,
                             std::string& residuals) {
  const muscle::CalibrationResult result = muscle::calibrate(head, rig, targets, poses);
  residuals = "calibration (rest mouth width " + fixed3(rig.mouthWidth * 1000) + " mm)\n" +
              "  measure                     measured   range              fitted\n";
  for (const auto& r : result.residuals) {
    char line[160];
    auto end = [](float v) { return std::isnan(v) ? std::string("   -  ") : fixed3(v); };
    std::snprintf(line, sizeof line, "  %-26s %8s   [%6s, %6s]   %s\n", r.name.c_str(), fixed3(r.measured).c_str(),
                  end(r.lo).c_str(), end(r.hi).c_str(), r.fitted.empty() ? "" : ("= " + r.fitted).c_str());
    residuals += line;
  }
  if (!result.ok()) {
    std::string what = "calibration cannot reach the lip targets:";
    for (const auto& m : result.misses) what += "\n  " + m;
    throw Error(ErrorKind::Input, what);
  }
  muscle::FaceRig fitted = result.rig;
  fitted.calibrationSource = source;
  return fitted;
}

muscle::FaceRig calibrateRigTo(const AssetPaths& paths, const muscle::Head& head, const muscle::FaceRig& rig,
                               std::string& residuals) {
  const muscle::LipTargets targets = loadLipTargets(paths);
  const auto poses = targetPoses(targets, loadVisemeTable(paths), frontend::Frontend(loadLexicon(paths)),
                                 loadDurations(paths), paths.orDefault(paths.targets, "lip_targets.yaml"));
  const std::string source =
      calibrationSource(paths.targets.value_or("lip_targets.yaml"), paths.table.value_or("visemes.yaml"), targets.rate);
  return calibrateRig(head, rig, targets, poses, source, residuals);
}

}  // namespace kouxing::pipeline
