// rigcal DATA_DIR HEAD.glb UNCALIBRATED.rig.yaml OUT.rig.yaml: the default head's rig fitted to the
// lip targets of DATA_DIR (lip_targets.yaml, through visemes.yaml, durations.yaml and the lexicon),
// as `kouxing rig --calibrate` fits it (pipeline/calibration.h), at set-up. The residual table on
// standard output; OUT appears whole (a temporary file renamed), or not at all.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "kouxing/error.h"
#include "muscle/rig.h"
#include "pipeline/assets.h"
#include "pipeline/calibration.h"
#include "support/files.h"

int main(int argc, char** argv) {
  using namespace kouxing;
  if (argc != 5) {
    std::cerr << "usage: rigcal DATA_DIR HEAD.glb UNCALIBRATED.rig.yaml OUT.rig.yaml\n";
    return 2;
  }
  const std::string out = argv[4];
  std::string residuals;
  try {
    pipeline::AssetPaths paths;
    paths.dataDir = argv[1];
    const muscle::Head head = pipeline::loadHead(argv[2]);
    muscle::FaceRig rig;
    try {
      rig = muscle::parseRigYaml(support::readFile(argv[3]), head.skin);
    } catch (const Error& e) {
      throw e.in(argv[3]);
    }
    const muscle::FaceRig fitted = pipeline::calibrateRigTo(paths, head, rig, residuals);
    std::cout << residuals;
    const std::string temporary = out + ".partial";
    {
      std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
      file << muscle::writeRigYaml(fitted);
      if (!file.flush()) throw Error(ErrorKind::Input, "cannot write", temporary);
    }
    std::filesystem::rename(temporary, out);
  } catch (const Error& e) {
    std::cout << residuals;
    std::cerr << "rigcal: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rigcal: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
