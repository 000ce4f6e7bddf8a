#include "app/loop_lag_probe.hpp"

namespace fg {

void LoopLagProbe::start() {
    stopped_ = false;
    arm();
}

void LoopLagProbe::stop() {
    stopped_ = true;
    timer_.cancel();
}

void LoopLagProbe::arm() {
    // From now, not from the last deadline: one long stall counts once, not as a burst
    // of late catch-up ticks.
    timer_.expires_after(idle_ && idle_() ? kLoopProbeIdlePeriod : kLoopProbePeriod);
    timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec || stopped_) return;
        meter_.on_probe(timer_.expiry(), Clock::now());
        arm();
    });
}

}  // namespace fg
