// Frame times for sampling control curves: integer milliseconds computed from the frame
// index (index × 1000 / fps), never accumulated, so no drift at any frame rate.
#pragma once

#include <cstdint>

namespace kouxing::coart {

// Time of frame `index` at `fps` frames per second, rounded down to a millisecond.
std::int64_t frameTimeMs(std::int64_t index, int fps);
// Number of frames needed to cover [0, durationMs] (the last frame at or after the end).
std::int64_t frameCount(std::int64_t durationMs, int fps);

}  // namespace kouxing::coart
