#include "core/loop_lag.hpp"

#include <algorithm>

namespace fg {

void LoopLagMeter::on_probe(TimePoint due, TimePoint ran) {
    const auto late = std::max(ran - due, Clock::duration::zero());
    lag_.last_ms = std::chrono::duration<double, std::milli>(late).count();
    lag_.max_ms = std::max(lag_.max_ms, lag_.last_ms);
    ++lag_.samples;
}

}  // namespace fg
