// Morph targets for the muscle core: a linear basis fitted to its deformations over a corpus of
// poses, so that a glTF player (which can only add weighted offsets to a rest mesh) reproduces
// the face kouxing computes (jaw rotation, Waters' muscles, Zhou & Wang's sub-movements and the
// lip contact, none of them a plain sum of offsets).
//
// The first target is the jaw: the head posed at jaw_open 1, minus rest; its weight is the
// jaw_open control. The rest is principal component analysis (Pearson 1901; computed through
// the poses' Gram matrix, Eigen's self-adjoint eigensolver) of what the jaw target leaves: each
// pose's offsets minus jaw_open times the jaw target. The basis keeps the fewest components
// with which every held-out pose's lip landmarks (the inner and outer lip contours, the corners,
// the tops and bottoms of the lips, and the lower incisors' edge for the jaw) come back within
// the tolerance. Each component is scaled so that its weights over the training poses lie in
// −1 … 1.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "muscle/controls.h"
#include "muscle/face_model.h"
#include "muscle/mesh.h"

namespace kouxing::exporting {

// Offsets of every vertex of a head's parts (muscle::kHeadParts order, each part's vertices in
// order), one vec3 per vertex: what a morph target holds.
using HeadOffsets = std::vector<glm::vec3>;
// The posed head's offsets from the rest head (same topology).
HeadOffsets headOffsets(const muscle::Head& posed, const muscle::Head& rest);
// The rest head moved by `offsets` (normals recomputed): what a player shows for those offsets.
muscle::Head offsetHead(const muscle::Head& rest, const HeadOffsets& offsets);
// Where each part's vertices start in a HeadOffsets, and how many vertices in all.
std::array<std::size_t, std::size(muscle::kHeadParts) + 1> partOffsets(const muscle::Head& head);
// Where one part's vertices start (`part`: e.g. &Head::tongue).
std::size_t partStart(const muscle::Head& head, muscle::Mesh muscle::Head::*part);

struct FitOptions {
  float toleranceMm = 0.5f;  // the largest landmark error allowed on a held-out pose
  int maxComponents = 48;
};

// The fitted basis and how well it fits.
struct MorphBasis {
  HeadOffsets jaw;                      // the head at jaw_open 1, minus rest
  std::vector<HeadOffsets> components;  // principal components, scaled (see above)
  std::vector<float> scales;            // each component's scale (its training weights' largest magnitude)
  // Each component's weights over the training poses, lowest and highest (−1 … 1; one of them ±1).
  std::vector<float> trainingLowest, trainingHighest;
  // For each basis size tried (1 … the components kept, then as many more as were computed):
  // the held-out poses' landmark error, largest and root mean square, in millimetres.
  struct Fit {
    int size;  // principal components, not counting the jaw
    float maxMm, rmsMm;
  };
  std::vector<Fit> fits;
  bool withinTolerance = false;  // whether some size met the tolerance (else the largest is kept)
  std::size_t trainingPoses = 0, heldOutPoses = 0, landmarks = 0;
  std::size_t targetCount() const { return 1 + components.size(); }
};

// Fits the basis to `training` poses, sizes it on `heldOut`. Both must be non-empty.
MorphBasis fitMorphBasis(const muscle::FaceModel& model, const std::vector<muscle::Controls>& training,
                         const std::vector<muscle::Controls>& heldOut, const FitOptions& options = {});

// A pose's weights for the basis's targets: jaw_open first, then the components' (least squares
// over every vertex: the components are orthogonal). The rest pose gives all zeros.
std::vector<float> morphWeights(const MorphBasis& basis, const muscle::FaceModel& model, const muscle::Controls& pose);
// The same for offsets already computed (`offsets` of the posed head; `jawOpen` its control).
std::vector<float> morphWeights(const MorphBasis& basis, const HeadOffsets& offsets, float jawOpen);

// The landmark vertices the fit is judged on, as indices into a HeadOffsets.
std::vector<std::uint32_t> lipAndJawLandmarks(const muscle::FaceModel& model);

}  // namespace kouxing::exporting
