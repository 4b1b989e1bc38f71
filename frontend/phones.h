// The phone inventory of Mandarin as kouxing uses it, and the decomposition of a syllable
// into its phones (initial, medial, nucleus, coda), each named in IPA.
// Values follow the usual broad transcription of Standard Mandarin (Duanmu 2007; Lin 2007),
// as summarised in docs/models.md §4.1–4.2.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "frontend/syllable.h"

namespace kouxing::frontend {

enum class Phone : std::uint8_t {
  Silence,  // sil: a pause
  // consonants (initials)
  P,
  Ph,
  M,
  F,
  T,
  Th,
  N,
  L,
  K,
  Kh,
  X,  // [p pʰ m f t tʰ n l k kʰ x]: b p m f d t n l g k h
  Tc,
  Tch,
  C,  // [tɕ tɕʰ ɕ]: j q x
  Tr,
  Trh,
  Sr,
  Rr,  // [ʈʂ ʈʂʰ ʂ ɻ]: zh ch sh r
  Ts,
  Tsh,
  S,  // [ts tsʰ s]: z c s
  // medials (on-glides)
  GlideJ,
  GlideW,
  GlideH,  // [j w ɥ]: i u ü before a vowel
  // vowels (nuclei)
  A,         // [a]  a, an, ai, ia, ua
  BackA,     // [ɑ]  ao, ang
  O,         // [o]  o, uo, ou
  Gamma,     // [ɤ]  e
  OpenE,     // [ɛ]  ê, ie, üe, ian, üan
  CloseE,    // [e]  ei, uei
  Schwa,     // [ə]  en, eng
  I,         // [i]  i, in, ing
  U,         // [u]  u
  Y,         // [y]  ü, ün
  UpsilonV,  // [ʊ]  ong, iong
  ApicalZ,   // [ɿ]  -i after z c s
  ApicalR,   // [ʅ]  -i after zh ch sh r
  Rhotic,    // [ɚ]  er
  SyllabicM,
  SyllabicN,
  SyllabicNg,  // [m̩ n̩ ŋ̍] interjections
  // codas
  OffI,    // [i̯]  ai, ei, uai, uei
  OffU,    // [u̯]  ao, ou, iao, iou
  CodaN,   // [n]
  CodaNg,  // [ŋ]
  CodaR,   // [ɚ̯]  erhua r-colouring
  Count
};

enum class PhoneRole : std::uint8_t { Pause, Initial, Medial, Nucleus, Coda };

// Broad classes that the duration model and later the viseme table key on.
enum class PhoneClass : std::uint8_t {
  Pause,
  UnaspiratedStop,       // b d g
  AspiratedStop,         // p t k
  UnaspiratedAffricate,  // z zh j
  AspiratedAffricate,    // c ch q
  Fricative,             // f s sh x h
  Sonorant,              // m n l r
  Glide,                 // medial i u ü
  Vowel,                 // nucleus
  OffGlide,              // coda i u
  NasalCoda,             // coda n ng
  RhoticCoda,            // erhua
  Count
};

inline constexpr int kPhoneCount = static_cast<int>(Phone::Count);
inline constexpr int kPhoneClassCount = static_cast<int>(PhoneClass::Count);

std::string_view ipa(Phone phone);  // "ʈʂ", "sil"
std::string_view roleName(PhoneRole role);
std::string_view phoneClassName(PhoneClass c);  // "aspirated_stop"
PhoneClass phoneClass(Phone phone, PhoneRole role);
// Finds a phone by its IPA name; Phone::Count when unknown.
Phone phoneFromIpa(std::string_view name);

struct SyllablePhone {
  Phone phone;
  PhoneRole role;
};

// The phones of a syllable in order. Erhua drops a coda n or i and adds r-colouring
// (wánr ≈ [wɐɚ], MODELS.md §4.3 rule 8).
std::vector<SyllablePhone> syllablePhones(const Syllable& syllable);

}  // namespace kouxing::frontend
