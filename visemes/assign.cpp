#include "visemes/assign.h"

namespace kouxing::visemes {

VisemeTrack assignVisemes(const frontend::PhoneTrack& phones, const VisemeTable& table) {
  VisemeTrack out;
  out.reserve(phones.phones.size());
  for (const auto& p : phones.phones)
    out.push_back({p.startMs, p.endMs, table.classOfPhone[static_cast<int>(p.phone)], p.phone, p.syllable});
  return out;
}

}  // namespace kouxing::visemes
