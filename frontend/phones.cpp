// Syllable → phones. See phones.h for the sources.
#include "frontend/phones.h"

#include <array>

namespace kouxing::frontend {
namespace {

constexpr std::array<std::string_view, kPhoneCount> kIpa = {
    "sil", "p", "pʰ", "m",  "f",   "t", "tʰ", "n", "l", "k", "kʰ", "x", "tɕ", "tɕʰ", "ɕ", "ʈʂ",
    "ʈʂʰ", "ʂ", "ɻ",  "ts", "tsʰ", "s", "j",  "w", "ɥ", "a", "ɑ",  "o", "ɤ",  "ɛ",   "e", "ə",
    "i",   "u", "y",  "ʊ",  "ɿ",   "ʅ", "ɚ",  "m̩", "n̩", "ŋ̍", "i̯",  "u̯", "n",  "ŋ",   "ɚ̯"};

constexpr std::array<Phone, kInitialCount> kInitialPhone = {
    Phone::Silence, Phone::P,  Phone::Ph, Phone::M,  Phone::F,   Phone::T,   Phone::Th, Phone::N,
    Phone::L,       Phone::K,  Phone::Kh, Phone::X,  Phone::Tc,  Phone::Tch, Phone::C,  Phone::Tr,
    Phone::Trh,     Phone::Sr, Phone::Rr, Phone::Ts, Phone::Tsh, Phone::S};

struct FinalParts {
  Phone medial, nucleus, coda;  // Phone::Silence = absent
};
constexpr Phone _ = Phone::Silence;

constexpr std::array<FinalParts, kFinalCount> kFinalParts = {{
    {_, Phone::A, _},                                 // a
    {_, Phone::O, _},                                 // o
    {_, Phone::Gamma, _},                             // e
    {_, Phone::OpenE, _},                             // ê
    {_, Phone::Rhotic, _},                            // er
    {_, Phone::A, Phone::OffI},                       // ai
    {_, Phone::CloseE, Phone::OffI},                  // ei
    {_, Phone::BackA, Phone::OffU},                   // ao
    {_, Phone::O, Phone::OffU},                       // ou
    {_, Phone::A, Phone::CodaN},                      // an
    {_, Phone::Schwa, Phone::CodaN},                  // en
    {_, Phone::BackA, Phone::CodaNg},                 // ang
    {_, Phone::Schwa, Phone::CodaNg},                 // eng
    {_, Phone::UpsilonV, Phone::CodaNg},              // ong
    {_, Phone::I, _},                                 // i
    {Phone::GlideJ, Phone::A, _},                     // ia
    {Phone::GlideJ, Phone::OpenE, _},                 // ie
    {Phone::GlideJ, Phone::BackA, Phone::OffU},       // iao
    {Phone::GlideJ, Phone::O, Phone::OffU},           // iou
    {Phone::GlideJ, Phone::OpenE, Phone::CodaN},      // ian
    {_, Phone::I, Phone::CodaN},                      // in
    {Phone::GlideJ, Phone::BackA, Phone::CodaNg},     // iang
    {_, Phone::I, Phone::CodaNg},                     // ing
    {Phone::GlideJ, Phone::UpsilonV, Phone::CodaNg},  // iong
    {Phone::GlideJ, Phone::O, _},                     // io
    {_, Phone::U, _},                                 // u
    {Phone::GlideW, Phone::A, _},                     // ua
    {Phone::GlideW, Phone::O, _},                     // uo
    {Phone::GlideW, Phone::A, Phone::OffI},           // uai
    {Phone::GlideW, Phone::CloseE, Phone::OffI},      // uei
    {Phone::GlideW, Phone::A, Phone::CodaN},          // uan
    {Phone::GlideW, Phone::Schwa, Phone::CodaN},      // uen
    {Phone::GlideW, Phone::BackA, Phone::CodaNg},     // uang
    {Phone::GlideW, Phone::Schwa, Phone::CodaNg},     // ueng
    {_, Phone::Y, _},                                 // ü
    {Phone::GlideH, Phone::OpenE, _},                 // üe
    {Phone::GlideH, Phone::OpenE, Phone::CodaN},      // üan
    {_, Phone::Y, Phone::CodaN},                      // ün
    {_, Phone::SyllabicM, _},                         // m
    {_, Phone::SyllabicN, _},                         // n
    {_, Phone::SyllabicNg, _},                        // ng
}};

}  // namespace

std::string_view ipa(Phone phone) { return kIpa[static_cast<int>(phone)]; }

std::string_view roleName(PhoneRole role) {
  static constexpr std::array<std::string_view, 5> kNames = {"pause", "initial", "medial", "nucleus", "coda"};
  return kNames[static_cast<int>(role)];
}

std::string_view phoneClassName(PhoneClass c) {
  static constexpr std::array<std::string_view, kPhoneClassCount> kNames = {"pause",
                                                                            "unaspirated_stop",
                                                                            "aspirated_stop",
                                                                            "unaspirated_affricate",
                                                                            "aspirated_affricate",
                                                                            "fricative",
                                                                            "sonorant",
                                                                            "glide",
                                                                            "vowel",
                                                                            "offglide",
                                                                            "nasal_coda",
                                                                            "rhotic_coda"};
  return kNames[static_cast<int>(c)];
}

PhoneClass phoneClass(Phone phone, PhoneRole role) {
  switch (role) {
    case PhoneRole::Pause: return PhoneClass::Pause;
    case PhoneRole::Medial: return PhoneClass::Glide;
    case PhoneRole::Nucleus: return PhoneClass::Vowel;
    case PhoneRole::Coda:
      if (phone == Phone::CodaN || phone == Phone::CodaNg) return PhoneClass::NasalCoda;
      if (phone == Phone::CodaR) return PhoneClass::RhoticCoda;
      return PhoneClass::OffGlide;
    case PhoneRole::Initial: break;
  }
  switch (phone) {
    case Phone::P:
    case Phone::T:
    case Phone::K: return PhoneClass::UnaspiratedStop;
    case Phone::Ph:
    case Phone::Th:
    case Phone::Kh: return PhoneClass::AspiratedStop;
    case Phone::Ts:
    case Phone::Tr:
    case Phone::Tc: return PhoneClass::UnaspiratedAffricate;
    case Phone::Tsh:
    case Phone::Trh:
    case Phone::Tch: return PhoneClass::AspiratedAffricate;
    case Phone::F:
    case Phone::S:
    case Phone::Sr:
    case Phone::C:
    case Phone::X: return PhoneClass::Fricative;
    default: return PhoneClass::Sonorant;
  }
}

Phone phoneFromIpa(std::string_view name) {
  for (int i = 0; i < kPhoneCount; ++i)
    if (kIpa[i] == name) return static_cast<Phone>(i);
  return Phone::Count;
}

std::vector<SyllablePhone> syllablePhones(const Syllable& syl) {
  std::vector<SyllablePhone> out;
  out.reserve(4);
  if (syl.initial != Initial::None) out.push_back({kInitialPhone[static_cast<int>(syl.initial)], PhoneRole::Initial});
  FinalParts parts = kFinalParts[static_cast<int>(syl.final)];
  // The "i" after z c s and zh ch sh r is an apical vowel, not [i] (MODELS.md §4.3 rule 5).
  if (syl.final == Final::I) {
    if (syl.initial == Initial::Z || syl.initial == Initial::C || syl.initial == Initial::S)
      parts.nucleus = Phone::ApicalZ;
    else if (syl.initial >= Initial::ZH && syl.initial <= Initial::R)
      parts.nucleus = Phone::ApicalR;
  }
  // After b p m f the final "o" is phonetically [uo]; we keep the spelled [o] nucleus and let
  // coarticulation supply the rounding.
  if (parts.medial != Phone::Silence) out.push_back({parts.medial, PhoneRole::Medial});
  out.push_back({parts.nucleus, PhoneRole::Nucleus});
  if (syl.erhua) {
    // r-colouring replaces a coda n or i; ng and u stay (nasalised/rounded before r).
    if (parts.coda == Phone::CodaNg || parts.coda == Phone::OffU) out.push_back({parts.coda, PhoneRole::Coda});
    out.push_back({Phone::CodaR, PhoneRole::Coda});
  } else if (parts.coda != Phone::Silence) {
    out.push_back({parts.coda, PhoneRole::Coda});
  }
  return out;
}

}  // namespace kouxing::frontend
