#pragma once
// How late the control loop runs its timers: Status `loop` (docs/mqtt-api.md). A timer
// due at `due` whose handler starts at `ran` was late by `ran - due`; a loop busy in a
// long handler (a slow disk scan, a blocking call) shows as lateness of every timer
// queued behind it. Pure: both times are passed in.

#include <cstdint>

#include "core/time.hpp"

namespace fg {

struct LoopLag {
    double last_ms = 0.0;       ///< the latest probe's lateness
    double max_ms = 0.0;        ///< the largest since the daemon started
    std::uint64_t samples = 0;  ///< probes measured
};

class LoopLagMeter {
  public:
    /// One probe: the timer was due at `due` and its handler ran at `ran` (a handler that
    /// ran early, which asio does not do, counts as 0).
    void on_probe(TimePoint due, TimePoint ran);
    const LoopLag& lag() const { return lag_; }

  private:
    LoopLag lag_;
};

}  // namespace fg
