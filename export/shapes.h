// Named shapes for other rigs: ARKit's 52 blend shapes (Apple's names and order), the 15 Oculus
// visemes as Ready Player Me and TalkingHead name them (`viseme_sil` … `viseme_U`) and the VRM
// 1.0 expressions (`aa ih ou ee oh blink`), each defined as a pose of kouxing's controls, or as a
// viseme class's target, or as zero where kouxing cannot make it yet. Data, not code: the
// default is assets/shapes.yaml (docs/formats.md), every shape with its reason.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "muscle/controls.h"
#include "visemes/table.h"

namespace kouxing::exporting {

// One named shape: the pose of kouxing's controls it stands for, or none (`zero`: the shape is
// exported, always 0, and `reason` says why kouxing cannot make it).
struct NamedShape {
  std::string name;
  std::optional<muscle::Controls> pose;
  // The shape's offsets are from this pose rather than from rest (`relative_to`): a corrective
  // shape such as ARKit's mouthClose, the lips closed over an open jaw, meant to be added to jawOpen.
  std::optional<muscle::Controls> relativeTo;
  // A shape of the face beyond speech (`follows: blink_l`, or `-eye_pitch` for its negative
  // side): its weight is that control's value, not solved; its offsets are the control at 1
  // (or −1), which `pose` then holds.
  std::optional<muscle::Control> follows;
  bool followsNegative = false;
  std::string reason;
  friend bool operator==(const NamedShape&, const NamedShape&) = default;
};

enum class ShapeSet : unsigned char { Arkit, Oculus, Vrm, Count };
inline constexpr int kShapeSetCount = static_cast<int>(ShapeSet::Count);
std::string_view shapeSetName(ShapeSet set);  // "arkit", "oculus", "vrm"
std::optional<ShapeSet> shapeSetNamed(std::string_view name);

// The names of each set in the order its users expect: ARKit as ARFaceAnchor.BlendShapeLocation
// lists them (eyeBlinkLeft … tongueOut), Oculus as OVRLipSync (sil PP FF TH DD kk CH SS nn RR aa
// E I O U, prefixed viseme_), VRM 1.0's preset expressions.
const std::vector<std::string_view>& shapeNames(ShapeSet set);

struct ShapeTable {
  std::string source;
  std::array<std::vector<NamedShape>, kShapeSetCount> sets;  // each in shapeNames' order
  const std::vector<NamedShape>& operator[](ShapeSet s) const { return sets[static_cast<int>(s)]; }
};

// Reads a shape table; a shape given as `class: A` takes that class's target from `table`.
// Every set must name each of its shapes once, no other; a shape has `pose`, `class`, `follows`
// (an alive control, muscle/controls.h) or `zero`, and a `reason`; `relative_to` (a pose) goes with `pose`. Throws
// InputError with the line and column.
ShapeTable parseShapeTable(std::string_view yamlText, const visemes::VisemeTable& table);

}  // namespace kouxing::exporting
