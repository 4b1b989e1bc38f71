// kouxing rig --calibrate: the lip targets and the viseme table the options name, fitted by the
// pipeline (pipeline/calibration.h); the residual table on standard error.
#include <iostream>

#include "cli/common.h"
#include "pipeline/calibration.h"

namespace kouxing::cli {

muscle::FaceRig calibrateRig(const Args& a, const muscle::Head& head, const muscle::FaceRig& rig) {
  const pipeline::AssetPaths paths = assetPaths(a);
  const muscle::LipTargets targets = pipeline::loadLipTargets(paths);
  const visemes::VisemeTable table = pipeline::loadVisemeTable(paths);
  const auto poses = pipeline::targetPoses(targets, table, makeFrontend(), loadDurations(Args{}),
                                           paths.orDefault(paths.targets, "lip_targets.yaml"));
  const std::string source = pipeline::calibrationSource(paths.targets.value_or("lip_targets.yaml"),
                                                         paths.table.value_or("visemes.yaml"), targets.rate);
  std::string residuals;
  try {
    muscle::FaceRig fitted = pipeline::calibrateRig(head, rig, targets, poses, source, residuals);
    std::cerr << "kouxing: " << residuals;
    return fitted;
  } catch (const Error&) {
    std::cerr << "kouxing: " << residuals;
    throw;
  }
}

}  // namespace kouxing::cli
