// Bounded least squares for named shapes (export/solve.h): min |A w − b|² with 0 ≤ w ≤ 1,
// by projected Gauss–Seidel sweeps over the normal equations (each step minimises exactly along
// one weight, then clamps: the classic method for box-constrained convex quadratics).
#include "export/solve.h"

#include <algorithm>
#include <cmath>

namespace kouxing::exporting {

HeadOffsets namedShapeOffsets(const muscle::FaceModel& model, const NamedShape& shape) {
  if (!shape.pose) return {};
  return headOffsets(model.deform(*shape.pose), shape.relativeTo ? model.deform(*shape.relativeTo) : model.rest());
}

ShapeSolver::ShapeSolver(const muscle::FaceModel& model, const std::vector<NamedShape>& shapes)
    : model_(model), landmarks_(lipAndJawLandmarks(model)), lipAndJaw_(landmarks_.size()) {
  // the tongue's tip (its most forward vertex), so that tongueOut can be told apart
  const auto& tongue = model.rest().tongue.positions;
  if (!tongue.empty()) {
    const auto tip = std::max_element(tongue.begin(), tongue.end(), [](auto& a, auto& b) { return a.z < b.z; });
    landmarks_.push_back(static_cast<std::uint32_t>(partOffsets(model.rest())[6] + (tip - tongue.begin())));
  }
  for (const NamedShape& shape : shapes) {
    offsets_.push_back(namedShapeOffsets(model, shape));
    std::vector<float> column(3 * landmarks_.size(), 0.0f);
    if (!offsets_.back().empty())
      for (std::size_t l = 0; l < landmarks_.size(); ++l)
        for (int k = 0; k < 3; ++k) column[3 * l + static_cast<std::size_t>(k)] = offsets_.back()[landmarks_[l]][k];
    columns_.push_back(std::move(column));
  }
  normal_.assign(shapes.size(), std::vector<double>(shapes.size(), 0.0));
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      double sum = 0;
      for (std::size_t r = 0; r < columns_[i].size(); ++r) sum += static_cast<double>(columns_[i][r]) * columns_[j][r];
      normal_[i][j] = sum;
    }
}

ShapeSolver::Solution ShapeSolver::solve(const HeadOffsets& posed) const {
  const std::size_t n = columns_.size();
  std::vector<double> target(3 * landmarks_.size());
  for (std::size_t l = 0; l < landmarks_.size(); ++l)
    for (int k = 0; k < 3; ++k) target[3 * l + static_cast<std::size_t>(k)] = posed[landmarks_[l]][k];
  std::vector<double> rhs(n, 0.0), w(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t r = 0; r < target.size(); ++r) rhs[i] += columns_[i][r] * target[r];
  // Sweeps until no weight moves by more than 1e-6 (or 500 sweeps: the default shapes settle
  // in far fewer).
  for (int sweep = 0; sweep < 500; ++sweep) {
    double moved = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (normal_[i][i] <= 1e-18) continue;
      double gradient = -rhs[i];
      for (std::size_t j = 0; j < n; ++j) gradient += normal_[i][j] * w[j];
      const double next = std::clamp(w[i] - gradient / normal_[i][i], 0.0, 1.0);
      moved = std::max(moved, std::abs(next - w[i]));
      w[i] = next;
    }
    if (moved < 1e-6) break;
  }
  Solution out;
  out.weights.assign(w.begin(), w.end());
  // What the shapes miss, on the lips and the jaw (ARKit has no shape for the tongue's tip and
  // back rising: the tip is fitted, for tongueOut, but not counted).
  double sum = 0;
  for (std::size_t l = 0; l < lipAndJaw_; ++l) {
    double e2 = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      double fitted = 0;
      for (std::size_t i = 0; i < n; ++i) fitted += w[i] * columns_[i][3 * l + k];
      e2 += (fitted - target[3 * l + k]) * (fitted - target[3 * l + k]);
    }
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
  return solve(headOffsets(model_.deform(pose), model_.rest()));
}

}  // namespace kouxing::exporting
