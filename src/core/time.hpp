#pragma once
// Time as core/ sees it: always passed in, never read from a clock here.

#include <chrono>
#include <cmath>
#include <cstdint>

namespace fg {

using Clock = std::chrono::steady_clock;
/// Monotonic time of the event loop; tests build it as `TimePoint{} + 1500ms`.
using TimePoint = Clock::time_point;
using Millis = std::chrono::milliseconds;

/// Wall-clock time in Unix milliseconds: file names and CamEvent timestamps.
using UnixMs = std::int64_t;

/// Decimal seconds from the configuration ("0.5", "4.35") to milliseconds, rounded to
/// the nearest: 4.35 * 1000 is 4349.999... in binary, and truncating would lose the ms
/// the operator wrote. Every seconds key goes through here.
inline Millis ms_from_seconds(double s) {
    return Millis(std::llround(s * 1000.0));
}

}  // namespace fg
