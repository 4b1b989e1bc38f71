// Fuzz target: the lip targets loader (assets/lip_targets.yaml). Whatever it accepts is
// consistent: every range has an end and is ordered, every fit names a listed target and
// searches an ordered interval inside [0, 2], every ordering names listed targets.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>

#include "muscle/calibrate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto t = kouxing::muscle::parseLipTargetsYaml(text);
    std::set<std::string> names;
    for (const auto& target : t.targets) {
      names.insert(target.name);
      for (const auto& [q, r] : target.ranges)
        if ((std::isnan(r.lo) && std::isnan(r.hi)) || r.lo > r.hi) std::abort();
    }
    for (const auto& f : t.fits)
      if (!names.count(f.target) || !(f.bounds.lo >= 0 && f.bounds.lo < f.bounds.hi && f.bounds.hi <= 2)) std::abort();
    for (const auto& o : t.orderings)
      for (const auto& g : o.groups)
        for (const auto& n : g)
          if (!names.count(n)) std::abort();
  } catch (const kouxing::muscle::RigError&) {
  }
  return 0;
}
