#include "core/watchdog_policy.hpp"

#include <algorithm>

namespace fg {

WatchdogPolicy::WatchdogPolicy(WatchdogSettings settings, TimePoint now)
    : settings_(settings), last_progress_(now) {}

Millis WatchdogPolicy::ping_period() const {
    return std::max(Millis(1), settings_.interval / 2);
}

void WatchdogPolicy::on_encoder_progress(TimePoint now) {
    last_progress_ = std::max(last_progress_, now);
}

std::optional<std::string> WatchdogPolicy::verdict(std::size_t frames_waiting, TimePoint now) {
    if (frames_waiting == 0) {  // idle is not stuck: the stall clock starts with the next frame
        last_progress_ = std::max(last_progress_, now);
        return std::nullopt;
    }
    const auto quiet = std::chrono::duration_cast<std::chrono::seconds>(now - last_progress_);
    if (now - last_progress_ < settings_.encoder_stall) return std::nullopt;
    return "encoder: no frame saved or failed for " + std::to_string(quiet.count()) + " s with " +
           std::to_string(frames_waiting) + " waiting";
}

}  // namespace fg
