#pragma once
// Test support: the trigger tags and frames that camera and encoder tests
// hand around (core/frame.hpp).

#include <cstdint>

#include "core/frame.hpp"

namespace fg::test {

/// A tag as the capture cycle makes it: trigger `index` of `cycle`, kept or a settle frame.
inline TriggerTag trigger_tag(std::uint64_t cycle, int index, bool keep, double heading_deg,
                              UnixMs unix_ms) {
    return TriggerTag{.cycle = cycle,
                      .index = index,
                      .keep = keep,
                      .heading_deg = heading_deg,
                      .unix_ms = unix_ms};
}

}  // namespace fg::test
