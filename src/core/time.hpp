#pragma once
// Time as core/ sees it: always passed in, never read from a clock here.

#include <chrono>
#include <cstdint>

namespace fg {

using Clock = std::chrono::steady_clock;
/// Monotonic time of the event loop; tests build it as `TimePoint{} + 1500ms`.
using TimePoint = Clock::time_point;
using Millis = std::chrono::milliseconds;

/// Wall-clock time in Unix milliseconds: file names and CamEvent timestamps.
using UnixMs = std::int64_t;

}  // namespace fg
