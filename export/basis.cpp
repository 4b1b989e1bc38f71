// Morph basis fitting (export/basis.h): principal components (Pearson 1901) of the muscle
// core's offsets beyond the jaw target, through the Gram matrix of the poses (Eigen).
#include "export/basis.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "kouxing/error.h"

namespace kouxing::exporting {

using muscle::Control;
using muscle::Controls;
using muscle::Head;

std::array<std::size_t, std::size(muscle::kHeadParts) + 1> partOffsets(const Head& head) {
  std::array<std::size_t, std::size(muscle::kHeadParts) + 1> at{};
  for (std::size_t k = 0; k < std::size(muscle::kHeadParts); ++k)
    at[k + 1] = at[k] + (head.*muscle::kHeadParts[k].member).positions.size();
  return at;
}

std::size_t partStart(const Head& head, muscle::Mesh Head::*part) {
  const auto at = partOffsets(head);
  for (std::size_t k = 0; k < std::size(muscle::kHeadParts); ++k)
    if (muscle::kHeadParts[k].member == part) return at[k];
  throw Error(ErrorKind::Argument, "not a part of the head");
}

HeadOffsets headOffsets(const Head& posed, const Head& rest) {
  HeadOffsets out;
  out.reserve(partOffsets(rest).back());
  for (const auto& part : muscle::kHeadParts) {
    const auto& p = (posed.*part.member).positions;
    const auto& r = (rest.*part.member).positions;
    if (p.size() != r.size())
      throw Error(ErrorKind::Argument, std::string("the posed ") + part.name + " has other vertices than the rest");
    for (std::size_t v = 0; v < p.size(); ++v) out.push_back(p[v] - r[v]);
  }
  return out;
}

muscle::Head offsetHead(const Head& rest, const HeadOffsets& offsets) {
  const auto at = partOffsets(rest);
  if (offsets.size() != at.back()) throw Error(ErrorKind::Argument, "offsets of another head");
  Head out = rest;
  for (std::size_t k = 0; k < std::size(muscle::kHeadParts); ++k) {
    muscle::Mesh& mesh = out.*muscle::kHeadParts[k].member;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) mesh.positions[v] += offsets[at[k] + v];
    if (!mesh.positions.empty()) muscle::computeNormals(mesh);
  }
  return out;
}

std::vector<std::uint32_t> lipAndJawLandmarks(const muscle::FaceModel& model) {
  const auto& rig = model.rig();
  std::vector<std::uint32_t> skin = {rig.mouth.p0LeftCorner, rig.mouth.p1UpperLipTop, rig.mouth.p2LowerLipBottom,
                                     rig.mouth.p4RightCorner};
  for (const auto* contour : {&rig.mouth.upperInner, &rig.mouth.lowerInner, &rig.upperOuter, &rig.lowerOuter})
    skin.insert(skin.end(), contour->begin(), contour->end());
  std::sort(skin.begin(), skin.end());
  skin.erase(std::unique(skin.begin(), skin.end()), skin.end());
  // The jaw: the lower incisors' edge at the midline (the highest lower tooth vertex within
  // 3 mm of the mouth's centre line).
  const auto& teeth = model.rest().lowerTeeth.positions;
  if (!teeth.empty()) {
    const float midX = rig.mouth.p3Centre.x;
    std::size_t best = teeth.size();
    for (std::size_t v = 0; v < teeth.size(); ++v)
      if (std::abs(teeth[v].x - midX) < 0.003f && (best == teeth.size() || teeth[v].y > teeth[best].y)) best = v;
    if (best < teeth.size())
      skin.push_back(static_cast<std::uint32_t>(partStart(model.rest(), &Head::lowerTeeth) + best));
  }
  return skin;
}

namespace {

float jawOf(const Controls& pose) { return std::clamp(pose[static_cast<int>(Control::JawOpen)], 0.0f, 1.0f); }

// What the jaw target leaves of a pose's offsets, as one column of floats.
void residualColumn(const HeadOffsets& offsets, const HeadOffsets& jaw, float jawOpen, float* column) {
  for (std::size_t v = 0; v < offsets.size(); ++v)
    for (int k = 0; k < 3; ++k) column[3 * v + k] = offsets[v][k] - jawOpen * jaw[v][k];
}

Eigen::MatrixXf residuals(const muscle::FaceModel& model, const std::vector<Controls>& poses, const HeadOffsets& jaw) {
  Eigen::MatrixXf out(static_cast<Eigen::Index>(3 * jaw.size()), static_cast<Eigen::Index>(poses.size()));
  for (std::size_t p = 0; p < poses.size(); ++p)
    residualColumn(headOffsets(model.deform(poses[p]), model.rest()), jaw, jawOf(poses[p]),
                   out.col(static_cast<Eigen::Index>(p)).data());
  return out;
}

}  // namespace

MorphBasis fitMorphBasis(const muscle::FaceModel& model, const std::vector<Controls>& training,
                         const std::vector<Controls>& heldOut, const FitOptions& options) {
  if (training.empty() || heldOut.empty())
    throw Error(ErrorKind::Argument, "the morph basis needs training and held-out poses");
  MorphBasis basis;
  basis.trainingPoses = training.size();
  basis.heldOutPoses = heldOut.size();
  Controls open{};
  open[static_cast<int>(Control::JawOpen)] = 1;
  basis.jaw = headOffsets(model.deform(open), model.rest());

  const Eigen::MatrixXf train = residuals(model, training, basis.jaw);
  // Principal directions from the Gram matrix (poses × poses, far smaller than vertices × poses):
  // train = U S Vᵀ, trainᵀ train = V S² Vᵀ, U = train V S⁻¹.
  const Eigen::MatrixXd gram = (train.transpose() * train).cast<double>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  const Eigen::Index poses = gram.rows();
  const double largest = std::max(eigen.eigenvalues()(poses - 1), 1e-30);
  std::vector<Eigen::VectorXf> directions;  // unit length, largest variance first
  for (Eigen::Index k = poses - 1; k >= 0 && static_cast<int>(directions.size()) < options.maxComponents; --k) {
    const double lambda = eigen.eigenvalues()(k);
    if (lambda <= largest * 1e-12) break;  // nothing left but rounding
    directions.push_back((train * eigen.eigenvectors().col(k).cast<float>()) / static_cast<float>(std::sqrt(lambda)));
  }

  // Size the basis on the held-out poses' landmarks.
  const std::vector<std::uint32_t> landmarks = lipAndJawLandmarks(model);
  basis.landmarks = landmarks.size();
  const Eigen::MatrixXf held = residuals(model, heldOut, basis.jaw);
  const auto kept = static_cast<Eigen::Index>(directions.size());
  Eigen::MatrixXf weights(kept, held.cols());
  for (Eigen::Index k = 0; k < kept; ++k) weights.row(k) = directions[static_cast<std::size_t>(k)].transpose() * held;
  Eigen::MatrixXf error(static_cast<Eigen::Index>(3 * landmarks.size()), held.cols());
  for (std::size_t l = 0; l < landmarks.size(); ++l)
    error.middleRows(static_cast<Eigen::Index>(3 * l), 3) =
        held.middleRows(3 * static_cast<Eigen::Index>(landmarks[l]), 3);
  int chosen = -1;
  const auto report = [&](int size) {
    float worst = 0;
    double sum = 0;
    for (Eigen::Index p = 0; p < error.cols(); ++p)
      for (std::size_t l = 0; l < landmarks.size(); ++l) {
        const float e = error.block(static_cast<Eigen::Index>(3 * l), p, 3, 1).squaredNorm();
        worst = std::max(worst, e);
        sum += e;
      }
    basis.fits.push_back({size, 1000 * std::sqrt(worst),
                          static_cast<float>(1000 * std::sqrt(sum / static_cast<double>(error.size() / 3)))});
    if (chosen < 0 && basis.fits.back().maxMm <= options.toleranceMm) chosen = size;
  };
  report(0);
  for (Eigen::Index k = 0; k < kept; ++k) {
    for (std::size_t l = 0; l < landmarks.size(); ++l)
      error.middleRows(static_cast<Eigen::Index>(3 * l), 3) -=
          directions[static_cast<std::size_t>(k)].segment(3 * static_cast<Eigen::Index>(landmarks[l]), 3) *
          weights.row(k);
    report(static_cast<int>(k + 1));
  }
  basis.withinTolerance = chosen >= 0;
  if (chosen < 0) chosen = static_cast<int>(kept);

  // Scale each kept component by its training weights' largest magnitude, so weights are −1 … 1.
  for (int k = 0; k < chosen; ++k) {
    const Eigen::VectorXf& d = directions[static_cast<std::size_t>(k)];
    const Eigen::RowVectorXf trained = d.transpose() * train;
    const float scale = std::max(trained.cwiseAbs().maxCoeff(), 1e-12f);
    basis.trainingLowest.push_back(trained.minCoeff() / scale);
    basis.trainingHighest.push_back(trained.maxCoeff() / scale);
    HeadOffsets component(basis.jaw.size());
    for (std::size_t v = 0; v < component.size(); ++v)
      component[v] = glm::vec3(d(static_cast<Eigen::Index>(3 * v)), d(static_cast<Eigen::Index>(3 * v + 1)),
                               d(static_cast<Eigen::Index>(3 * v + 2))) *
                     scale;
    basis.components.push_back(std::move(component));
    basis.scales.push_back(scale);
  }
  return basis;
}

std::vector<float> morphWeights(const MorphBasis& basis, const HeadOffsets& offsets, float jawOpen) {
  if (offsets.size() != basis.jaw.size()) throw Error(ErrorKind::Argument, "offsets of another head than the basis's");
  jawOpen = std::clamp(jawOpen, 0.0f, 1.0f);
  std::vector<float> out{jawOpen};
  for (std::size_t k = 0; k < basis.components.size(); ++k) {
    // the component is its unit direction times its scale: weight = direction · residual / scale
    double dot = 0;
    const HeadOffsets& c = basis.components[k];
    for (std::size_t v = 0; v < offsets.size(); ++v) {
      const glm::vec3 r = offsets[v] - jawOpen * basis.jaw[v];
      dot += static_cast<double>(c[v].x) * r.x + static_cast<double>(c[v].y) * r.y + static_cast<double>(c[v].z) * r.z;
    }
    const double s = basis.scales[k];
    out.push_back(static_cast<float>(dot / (s * s)));
  }
  return out;
}

// The basis is fitted to speech: the alive controls (lids, eyes, brows) are left out of the pose
// it is asked to match; named shapes that follow them carry those (export/shapes.h).
std::vector<float> morphWeights(const MorphBasis& basis, const muscle::FaceModel& model, const Controls& pose) {
  Controls speech = pose;
  std::fill(speech.begin() + muscle::kSpeechControlCount, speech.end(), 0.0f);
  return morphWeights(basis, headOffsets(model.deform(speech), model.rest()), jawOf(speech));
}

}  // namespace kouxing::exporting
