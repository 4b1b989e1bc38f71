#include "coart/sampling.h"

namespace kouxing::coart {

std::int64_t frameTimeMs(std::int64_t index, int fps) { return index * 1000 / fps; }

std::int64_t frameCount(std::int64_t durationMs, int fps) {
  if (durationMs <= 0) return 1;
  return (durationMs * fps + 999) / 1000 + 1;
}

}  // namespace kouxing::coart
