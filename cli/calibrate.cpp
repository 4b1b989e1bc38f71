// kouxing rig --calibrate: the lip targets, the poses the viseme table gives them, the fit.
#include <cstdio>
#include <iostream>

#include "cli/common.h"
#include "coart/blend.h"
#include "frontend/errors.h"
#include "visemes/assign.h"

namespace kouxing::cli {

std::string lipTargetsName(const Args& a) {
  const auto path = option(a, "--targets");
  return path ? *path : (dataDir() / "lip_targets.yaml").string();
}

muscle::LipTargets loadLipTargets(const Args& a) {
  const auto path = option(a, "--targets");
  const std::string name = lipTargetsName(a);
  try {
    return muscle::parseLipTargetsYaml(path ? readPath(*path) : readData("lip_targets.yaml"));
  } catch (const muscle::RigError& e) {
    throw rigInputError(name, e);
  }
}

std::vector<muscle::TargetPose> targetPoses(const muscle::LipTargets& targets, const visemes::VisemeTable& table,
                                            const std::string& name) {
  auto at = [&](const std::pair<int, int>& place) {
    return name + ":" + std::to_string(place.first) + ":" + std::to_string(place.second) + ": ";
  };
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
        throw BadInput(at(t.syllablePlace) + "target " + t.name + ": syllable '" + t.syllable + "': " + e.what());
      }
      const coart::Sampler sampler(visemes::assignVisemes(phones, table), table, coart::Options{});
      // the controls at the centre of the first phone of that name
      auto centreOf = [&](const std::string& ipa, const std::pair<int, int>& place) {
        for (const auto& p : phones.phones)
          if (frontend::ipa(p.phone) == ipa) return sampler.at((p.startMs + p.endMs) / 2);
        std::string has;
        for (const auto& p : phones.phones)
          if (p.syllable >= 0) has += (has.empty() ? "" : " ") + std::string(frontend::ipa(p.phone));
        throw BadInput(at(place) + "target " + t.name + ": '" + t.syllable + "' has no phone '" + ipa +
                       "' (its phones: " + has + ")");
      };
      pose.controls = centreOf(t.phone, t.phonePlace);
      if (!t.referencePhone.empty()) pose.reference = centreOf(t.referencePhone, t.referencePlace);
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
    result = muscle::calibrate(head, rig, targets, targetPoses(targets, table, lipTargetsName(a)));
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
