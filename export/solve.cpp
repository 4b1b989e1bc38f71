// Bounded least squares for named shapes (export/solve.h): min |A w − b|² with 0 ≤ w ≤ 1,
// by projected Gauss–Seidel sweeps over the normal equations (each step minimises exactly along
// one weight, then clamps: the classic method for box-constrained convex quadratics). Eigen
// holds the matrices.
#include "export/solve.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace kouxing::exporting {

namespace {

// The offsets of the landmark vertices, x, y, z of each in turn.
Eigen::VectorXd landmarkVector(const HeadOffsets& offsets, const std::vector<std::uint32_t>& landmarks) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(3 * landmarks.size()));
  for (std::size_t l = 0; l < landmarks.size(); ++l)
    for (int k = 0; k < 3; ++k) v(static_cast<Eigen::Index>(3 * l) + k) = offsets[landmarks[l]][k];
  return v;
}

}  // namespace

HeadOffsets namedShapeOffsets(const muscle::FaceModel& model, const NamedShape& shape) {
  if (!shape.pose) return {};
  return headOffsets(model.deform(*shape.pose), shape.relativeTo ? model.deform(*shape.relativeTo) : model.rest());
}

struct ShapeSolver::Matrices {
  Eigen::MatrixXd shapes;  // 3 × landmarks rows, a column per shape
  Eigen::MatrixXd normal;  // shapesᵀ shapes
};

ShapeSolver::ShapeSolver(const muscle::FaceModel& model, const std::vector<NamedShape>& shapes)
    : model_(model), landmarks_(lipAndJawLandmarks(model)), lipAndJaw_(landmarks_.size()) {
  // the tongue's tip (its most forward vertex), so that tongueOut can be told apart
  const auto& tongue = model.rest().tongue.positions;
  if (!tongue.empty()) {
    const auto tip = std::max_element(tongue.begin(), tongue.end(), [](auto& a, auto& b) { return a.z < b.z; });
    landmarks_.push_back(
        static_cast<std::uint32_t>(partStart(model.rest(), &muscle::Head::tongue) + (tip - tongue.begin())));
  }
  auto m = std::make_shared<Matrices>();
  m->shapes =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(3 * landmarks_.size()), static_cast<Eigen::Index>(shapes.size()));
  shapes_ = shapes;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    offsets_.push_back(namedShapeOffsets(model, shapes[i]));
    if (!offsets_.back().empty() && !shapes[i].follows)  // a follower is not solved
      m->shapes.col(static_cast<Eigen::Index>(i)) = landmarkVector(offsets_.back(), landmarks_);
  }
  m->normal = m->shapes.transpose() * m->shapes;
  matrices_ = std::move(m);
}

ShapeSolver::Solution ShapeSolver::solve(const HeadOffsets& posed) const {
  const Eigen::MatrixXd& a = matrices_->shapes;
  const Eigen::MatrixXd& normal = matrices_->normal;
  const Eigen::VectorXd target = landmarkVector(posed, landmarks_);
  const Eigen::VectorXd rhs = a.transpose() * target;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(a.cols());
  // Sweeps until no weight moves by more than 1e-6 (or 500 sweeps: the default shapes settle
  // in far fewer).
  for (int sweep = 0; sweep < 500; ++sweep) {
    double moved = 0;
    for (Eigen::Index i = 0; i < w.size(); ++i) {
      if (normal(i, i) <= 1e-18) continue;  // a shape that does not move the landmarks stays 0
      const double gradient = normal.row(i).dot(w) - rhs(i);
      const double next = std::clamp(w(i) - gradient / normal(i, i), 0.0, 1.0);
      moved = std::max(moved, std::abs(next - w(i)));
      w(i) = next;
    }
    if (moved < 1e-6) break;
  }
  Solution out;
  out.weights.assign(w.data(), w.data() + w.size());
  // What the shapes miss, on the lips and the jaw (ARKit has no shape for the tongue's tip and
  // back rising: the tip is fitted, for tongueOut, but not counted).
  const Eigen::VectorXd miss = (a * w - target).head(static_cast<Eigen::Index>(3 * lipAndJaw_));
  double sum = 0;
  for (std::size_t l = 0; l < lipAndJaw_; ++l) {
    const double e2 = miss.segment(static_cast<Eigen::Index>(3 * l), 3).squaredNorm();
    sum += e2;
    out.maxMm = std::max(out.maxMm, static_cast<float>(1000 * std::sqrt(e2)));
  }
  out.rmsMm = lipAndJaw_ == 0 ? 0.0f : static_cast<float>(1000 * std::sqrt(sum / static_cast<double>(lipAndJaw_)));
  return out;
}

HeadOffsets ShapeSolver::offsetsOf(const std::vector<float>& weights) const {
  HeadOffsets out(partOffsets(model_.rest()).back(), glm::vec3(0));
  for (std::size_t i = 0; i < offsets_.size() && i < weights.size(); ++i)
    if (!offsets_[i].empty() && weights[i] != 0)
      for (std::size_t v = 0; v < out.size(); ++v) out[v] += weights[i] * offsets_[i][v];
  return out;
}

ShapeSolver::Solution ShapeSolver::solve(const muscle::Controls& pose) const {
  muscle::Controls speech = pose;
  std::fill(speech.begin() + muscle::kSpeechControlCount, speech.end(), 0.0f);
  Solution out = solve(headOffsets(model_.deform(speech), model_.rest()));
  for (std::size_t i = 0; i < shapes_.size() && i < out.weights.size(); ++i)
    if (const auto& c = shapes_[i].follows) {
      const float v = pose[static_cast<int>(*c)] * (shapes_[i].followsNegative ? -1.0f : 1.0f);
      out.weights[i] = std::clamp(v, 0.0f, 1.0f);
    }
  return out;
}

}  // namespace kouxing::exporting
