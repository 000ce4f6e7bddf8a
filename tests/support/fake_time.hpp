#pragma once
// Test support: fake time for the pure core (core/time.hpp). Every TimePoint
// in a unit test is TimePoint{} + N ms of tower time, so hours pass in a
// microsecond and every deadline is an exact number.

#include <chrono>

#include "core/time.hpp"

namespace fg::test {

/// The tower time `ms` milliseconds after the test's epoch.
inline TimePoint at(long ms) {
    return TimePoint{} + Millis(ms);
}

/// The inverse of at(): milliseconds since the test's epoch.
inline long ms_of(TimePoint t) {
    return static_cast<long>(std::chrono::duration_cast<Millis>(t.time_since_epoch()).count());
}

}  // namespace fg::test
