// Mandarin viseme classes (MODELS.md §5.2): consonants by place, vowels by height and
// rounding. The mapping from phones is here; targets and coarticulation parameters will come
// from a YAML table under assets/.
#pragma once

#include <string_view>

#include "frontend/phones.h"

namespace kouxing::visemes {

enum class VisemeClass : unsigned char {
  SIL,
  BPM,
  F,
  DTN,
  L,
  GKH,
  JQX,
  ZCS,
  ZHCHSH,
  R,
  A,
  O,
  E,
  EH,
  I,
  U,
  UE,
  ER,
  API,
  Count
};
inline constexpr int kVisemeClassCount = static_cast<int>(VisemeClass::Count);

std::string_view visemeClassName(VisemeClass v);
VisemeClass visemeClassOf(frontend::Phone phone);

}  // namespace kouxing::visemes
