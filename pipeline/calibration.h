// The rig's maxima fitted to measured lips (muscle/calibrate.h): each lip target posed through the
// viseme table as a sustained syllable, then the fit. What `kouxing rig --calibrate` and the
// build's calibration of the default head run.
#pragma once

#include <string>
#include <vector>

#include "frontend/track.h"
#include "frontend/utterance.h"
#include "muscle/calibrate.h"
#include "pipeline/assets.h"
#include "visemes/table.h"

namespace kouxing::pipeline {

// Each target's pose: the controls at the centre of its phone (and of its reference phone) in
// its syllable, spoken at the targets' rate. A syllable or phone it cannot pose is an Error
// placed in `targetsName` at the target's line and column.
std::vector<muscle::TargetPose> targetPoses(const muscle::LipTargets& targets, const visemes::VisemeTable& table,
                                            const frontend::Frontend& frontend,
                                            const frontend::DurationModel& durations, const std::string& targetsName);

// What a rig says it was fitted against: "kouxing rig --calibrate against TARGETS with TABLE at
// RATE syllables/s", the command that does it again.
std::string calibrationSource(const std::string& targets, const std::string& table, float rate);

// The fitted rig. Its residual table goes into `residuals` as text (measured against range, in
// W0; mm quantities in mm), also when a target is out of reach, which is an Error listing the
// misses. `source` says in the rig file what it was fitted against.
muscle::FaceRig calibrateRig(const muscle::Head& head, const muscle::FaceRig& rig, const muscle::LipTargets& targets,
                             const std::vector<muscle::TargetPose>& poses, const std::string& source,
                             std::string& residuals);

// The whole calibration from files: the lip targets and the viseme table of `paths` (their
// defaults: lip_targets.yaml, visemes.yaml), the duration model and the lexicon, posed and fitted,
// the source named after the files given. What `kouxing rig --calibrate` and tools/rigcal run.
muscle::FaceRig calibrateRigTo(const AssetPaths& paths, const muscle::Head& head, const muscle::FaceRig& rig,
                               std::string& residuals);

}  // namespace kouxing::pipeline
