// kouxing rig --calibrate: the lip targets, the poses the viseme table gives them, the fit.
#include <cstdio>
#include <iostream>

#include "cli/common.h"
#include "coart/blend.h"
#include "frontend/errors.h"
#include "visemes/assign.h"

namespace kouxing::cli {

muscle::LipTargets loadLipTargets(const Args& a) {
  const auto path = option(a, "--targets");
  const std::string name = path ? *path : (dataDir() / "lip_targets.yaml").string();
  try {
    return muscle::parseLipTargetsYaml(path ? readPath(*path) : readData("lip_targets.yaml"));
  } catch (const muscle::RigError& e) {
    throw rigInputError(name, e);
  }
}

std::vector<muscle::TargetPose> targetPoses(const muscle::LipTargets& targets, const visemes::VisemeTable& table) {
  const frontend::Frontend fe = makeFrontend();
  const frontend::DurationModel durations = loadDurations(Args{});
  std::vector<muscle::TargetPose> poses;
  for (const auto& t : targets.targets) {
    muscle::TargetPose pose;
    if (!t.syllable.empty()) {
      frontend::PhoneTrack phones;
      try {
        phones = frontend::timePhones(fe.analyse(t.syllable), durations, targets.rate);
      } catch (const kouxing::InputError& e) {
        throw BadInput("lip targets: target " + t.name + ": syllable '" + t.syllable + "': " + e.what());
      }
      const coart::Sampler sampler(visemes::assignVisemes(phones, table), table, coart::Options{});
      // the controls at the centre of the first phone of that name
      auto at = [&](const std::string& ipa) {
        for (const auto& p : phones.phones)
          if (frontend::ipa(p.phone) == ipa) return sampler.at((p.startMs + p.endMs) / 2);
        throw BadInput("lip targets: target " + t.name + ": '" + t.syllable + "' has no phone " + ipa);
      };
      pose.controls = at(t.phone);
      if (!t.referencePhone.empty()) pose.reference = at(t.referencePhone);
    }
    poses.push_back(pose);
  }
  return poses;
}

muscle::FaceRig calibrateRig(const Args& a, const muscle::Head& head, const muscle::FaceRig& rig) {
  const muscle::LipTargets targets = loadLipTargets(a);
  const visemes::VisemeTable table = loadVisemeTable(a);
  muscle::CalibrationResult result;
  try {
    result = muscle::calibrate(head, rig, targets, targetPoses(targets, table));
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  // The residual table: measured against its range, in W0 (mm quantities in mm).
  std::cerr << "kouxing: calibration (rest mouth width " << fixed3(rig.mouthWidth * 1000) << " mm)\n";
  std::cerr << "  measure                     measured   range              fitted\n";
  for (const auto& r : result.residuals) {
    char line[160];
    auto end = [](float v) { return std::isnan(v) ? std::string("   -  ") : fixed3(v); };
    std::snprintf(line, sizeof line, "  %-26s %8s   [%6s, %6s]   %s\n", r.name.c_str(), fixed3(r.measured).c_str(),
                  end(r.lo).c_str(), end(r.hi).c_str(), r.fitted.empty() ? "" : ("= " + r.fitted).c_str());
    std::cerr << line;
  }
  if (!result.ok()) {
    std::string what = "calibration cannot reach the lip targets:";
    for (const auto& m : result.misses) what += "\n  " + m;
    throw BadInput(what);
  }
  result.rig.calibrationSource = "kouxing rig --calibrate against " +
                                 (option(a, "--targets") ? *option(a, "--targets") : std::string("lip_targets.yaml")) +
                                 " with " +
                                 (option(a, "--table") ? *option(a, "--table") : std::string("visemes.yaml")) + " at " +
                                 shortest(targets.rate) + " syllables/s";
  return result.rig;
}

}  // namespace kouxing::cli
