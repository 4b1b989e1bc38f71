// kouxing rig --calibrate: the lip targets and the viseme table the options name, fitted by the
// pipeline (pipeline/calibration.h); the residual table on standard error.
#include <iostream>

#include "cli/common.h"
#include "pipeline/calibration.h"

namespace kouxing::cli {

muscle::FaceRig calibrateRig(const Args& a, const muscle::Head& head, const muscle::FaceRig& rig) {
  std::string residuals;
  try {
    muscle::FaceRig fitted = pipeline::calibrateRigTo(assetPaths(a), head, rig, residuals);
    std::cerr << "kouxing: " << residuals;
    return fitted;
  } catch (const Error&) {
    std::cerr << "kouxing: " << residuals;
    throw;
  }
}

}  // namespace kouxing::cli
