#include "visemes/viseme_class.h"

#include <array>

namespace kouxing::visemes {

using frontend::Phone;

std::string_view visemeClassName(VisemeClass v) {
  static constexpr std::array<std::string_view, kVisemeClassCount> kNames = {
      "SIL", "BPM", "F", "DTN", "L", "GKH", "JQX", "ZCS", "ZHCHSH", "R",
      "A",   "O",   "E", "EH",  "I", "U",   "UE",  "ER",  "API"};
  return kNames[static_cast<int>(v)];
}

VisemeClass visemeClassOf(Phone p) {
  switch (p) {
    case Phone::Silence: return VisemeClass::SIL;
    case Phone::P:
    case Phone::Ph:
    case Phone::M: return VisemeClass::BPM;
    case Phone::F: return VisemeClass::F;
    case Phone::T:
    case Phone::Th:
    case Phone::N:
    case Phone::CodaN: return VisemeClass::DTN;
    case Phone::L: return VisemeClass::L;
    case Phone::K:
    case Phone::Kh:
    case Phone::X:
    case Phone::CodaNg: return VisemeClass::GKH;
    case Phone::Tc:
    case Phone::Tch:
    case Phone::C: return VisemeClass::JQX;
    case Phone::Ts:
    case Phone::Tsh:
    case Phone::S: return VisemeClass::ZCS;
    case Phone::Tr:
    case Phone::Trh:
    case Phone::Sr: return VisemeClass::ZHCHSH;
    case Phone::Rr: return VisemeClass::R;
    case Phone::A:
    case Phone::BackA: return VisemeClass::A;
    case Phone::O: return VisemeClass::O;
    case Phone::Gamma:
    case Phone::Schwa: return VisemeClass::E;
    case Phone::OpenE:
    case Phone::CloseE: return VisemeClass::EH;
    case Phone::I:
    case Phone::GlideJ:
    case Phone::OffI: return VisemeClass::I;
    case Phone::U:
    case Phone::GlideW:
    case Phone::OffU:
    case Phone::UpsilonV: return VisemeClass::U;
    case Phone::Y:
    case Phone::GlideH: return VisemeClass::UE;
    case Phone::Rhotic:
    case Phone::CodaR: return VisemeClass::ER;
    case Phone::ApicalZ:
    case Phone::ApicalR: return VisemeClass::API;
    case Phone::SyllabicM: return VisemeClass::BPM;
    case Phone::SyllabicN: return VisemeClass::DTN;
    case Phone::SyllabicNg: return VisemeClass::GKH;
    case Phone::Count: break;
  }
  return VisemeClass::SIL;
}

}  // namespace kouxing::visemes
