// A sentence's performance for other players (export/): the head as drawn, with morph targets
// fitted to the muscle core and their weights at each frame, as a glTF scene; the named shapes'
// weights (ARKit, VRM) solved from the posed head at each frame. The performance is the one
// `say` plays (pipeline/pipeline.h), so every export agrees with the video frame for frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "coart/blend.h"
#include "export/armature.h"
#include "export/basis.h"
#include "export/shapes.h"
#include "export/solve.h"
#include "frontend/utterance.h"
#include "gltf/animated.h"
#include "pipeline/pipeline.h"

namespace kouxing::pipeline {

// The poses the morph basis is fitted to (training) and sized on (held out): every syllable of
// the Mandarin inventory in the first tone, in alphabetical order, spoken at 3 and at 6 syllables
// a second for training; the inventory in another order (other neighbours, so other
// coarticulation) at 4.5 syllables a second, held out. Frames through `table` and `options` (so
// that the basis fits the table in use), a share of them kept to bound the fitting's cost.
struct PoseCorpus {
  std::vector<muscle::Controls> training, heldOut;
};
PoseCorpus fittingCorpus(const frontend::Frontend& frontend, const frontend::DurationModel& durations,
                         const visemes::VisemeTable& table, const coart::Options& options);

struct SceneOptions {
  int subdivisionLevels = render::Renderer::kDefaultSubdivisionLevels;
  // Named shape sets exported as morph targets besides the fitted ones (weights 0 throughout).
  std::vector<exporting::ShapeSet> shapeSets;
  // A Ready Player Me armature around the head (export/armature.h), the head skinned to Head.
  bool readyPlayerMeArmature = false;
  // A `neck` node at the head's pivot even when the curves never turn the head (the live page
  // turns it from the stream); without the armature only.
  bool neckNode = false;
  // The camera: the picture `say` would draw (framed on the model at rest).
  Picture picture;
  // What asset.extras.kouxing says about the audio: the WAV's file name beside the scene, and
  // where the speech starts in it (ms of lead silence).
  std::optional<std::string> audioFile;
  int audioStartMs = 0;
};

// The scene: one mesh "head" whose primitives are the parts (the skin as its subdivision surface,
// with its paint as vertex colours), morph targets jawOpen, kouxing_pc01 … and the named shapes,
// the curves' frames as a weights animation, a camera node.
gltf::AnimatedScene animatedScene(const muscle::FaceModel& model, const exporting::MorphBasis& basis,
                                  const coart::ControlCurves& curves, const exporting::ShapeTable& shapes,
                                  const SceneOptions& options);

// The named shapes' weights at each frame (frames × shapes, 0 … 1), solved from the posed head,
// and what the solve missed at the landmarks (root mean square over all frames, the largest).
struct ShapeWeights {
  std::vector<std::vector<float>> frames;
  float rmsMm = 0, maxMm = 0;
};
ShapeWeights solveShapeWeights(const muscle::FaceModel& model, const std::vector<exporting::NamedShape>& shapes,
                               const coart::ControlCurves& curves);

}  // namespace kouxing::pipeline
