#pragma once
// A timer on the control loop every kLoopProbePeriod whose only job is to measure how
// late it fires (core/loop_lag): the control loop's latency, Status `loop`.
//
// Threads: everything, the timer's handler included, runs on the io_context's thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "core/loop_lag.hpp"

namespace fg {

inline constexpr Millis kLoopProbePeriod{100};

class LoopLagProbe {
  public:
    explicit LoopLagProbe(boost::asio::io_context& io) : timer_(io) {}
    void start();
    void stop();
    const LoopLag& lag() const { return meter_.lag(); }

  private:
    void arm();
    boost::asio::steady_timer timer_;
    LoopLagMeter meter_;
    bool stopped_ = false;
};

}  // namespace fg
