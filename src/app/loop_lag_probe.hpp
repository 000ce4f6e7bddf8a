#pragma once
// A timer on the control loop every kLoopProbePeriod whose only job is to measure how
// late it fires (core/loop_lag): the control loop's latency, Status `loop`. While the
// daemon is idle (paused: no cycle runs) it fires every kLoopProbeIdlePeriod instead: a
// paused tower's loop has little to be late for, and ten wake-ups a second were a fifth
// of its idle CPU (docs/performance.md, Idle CPU).
//
// Threads: everything, the timer's handler included, runs on the io_context's thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <functional>
#include <utility>

#include "core/loop_lag.hpp"

namespace fg {

inline constexpr Millis kLoopProbePeriod{100};
inline constexpr Millis kLoopProbeIdlePeriod{1000};

class LoopLagProbe {
  public:
    explicit LoopLagProbe(boost::asio::io_context& io) : timer_(io) {}
    /// Asked at every arm: true while the daemon is idle (the slow period). Empty: never.
    void set_idle(std::function<bool()> idle) { idle_ = std::move(idle); }
    void start();
    void stop();
    const LoopLag& lag() const { return meter_.lag(); }

  private:
    void arm();
    boost::asio::steady_timer timer_;
    std::function<bool()> idle_;
    LoopLagMeter meter_;
    bool stopped_ = false;
};

}  // namespace fg
