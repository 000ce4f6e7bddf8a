#pragma once
// The wall clock, read in one place: Unix milliseconds for file names, CamEvent
// timestamps, Status times and Command ids. Header-only so firegimbalctl (which
// links only fg_core) shares it. core/ never calls it: time is passed in.

#include <chrono>
#include <cstdint>

#include "core/time.hpp"

namespace fg {

inline UnixMs unix_now_ms() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

/// Unix microseconds: the cycle timing line's trigger time (core/cycle_timing.hpp).
inline std::int64_t unix_now_us() {
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace fg
