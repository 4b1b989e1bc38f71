// Weights of named shapes (ARKit's, VRM's: export/shapes.h) for a posed head: the least-squares
// fit of the shapes' offsets to the pose's at the lip and jaw landmarks (export/basis.h) and the
// tongue's tip, each weight held to 0 … 1 (a bounded least-squares problem, solved by projected
// coordinate descent on its normal equations: convex, so it converges to the minimum).
#pragma once

#include <memory>
#include <vector>

#include "export/basis.h"
#include "export/shapes.h"
#include "muscle/face_model.h"

namespace kouxing::exporting {

// A named shape's offsets: its pose minus rest (or minus its relative_to pose); empty for a
// shape kouxing cannot make.
HeadOffsets namedShapeOffsets(const muscle::FaceModel& model, const NamedShape& shape);

class ShapeSolver {
 public:
  // Each shape's pose is deformed once here; a shape with no pose stays 0.
  ShapeSolver(const muscle::FaceModel& model, const std::vector<NamedShape>& shapes);

  struct Solution {
    std::vector<float> weights;  // one per shape, in the set's order, 0 … 1
    float rmsMm = 0, maxMm = 0;  // what the weighted shapes miss at the lip and jaw landmarks
  };
  Solution solve(const HeadOffsets& posed) const;
  // The speech's part of the pose solved (the alive controls left out: no shape of the lips has
  // them), and each `follows` shape given its control's value.
  Solution solve(const muscle::Controls& pose) const;

  // The weighted shapes' offsets of the whole head: what a rig made of these shapes shows.
  HeadOffsets offsetsOf(const std::vector<float>& weights) const;
  // Each shape's offsets of the whole head (zero shapes: empty), for the morph targets.
  const std::vector<HeadOffsets>& shapeOffsets() const { return offsets_; }
  std::size_t landmarkCount() const { return landmarks_.size(); }

 private:
  struct Matrices;  // the shapes' offsets at the landmarks (A) and AᵀA, in Eigen's types
  const muscle::FaceModel& model_;
  std::vector<std::uint32_t> landmarks_;  // the lips' and the jaw's, then the tongue's tip
  std::size_t lipAndJaw_ = 0;
  std::vector<HeadOffsets> offsets_;
  std::vector<NamedShape> shapes_;
  std::shared_ptr<const Matrices> matrices_;
};

}  // namespace kouxing::exporting
