#include "core/cycle_settings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fg {
namespace {

void require(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("capture cycle settings: ") + what);
}

}  // namespace

const char* to_string(ControlMode mode) {
    switch (mode) {
        case ControlMode::Sweep:
            return "sweep";
        case ControlMode::Point:
            return "point";
        case ControlMode::Pause:
            return "pause";
    }
    return "?";
}

CycleSettings validated_cycle_settings(CycleSettings s) {
    require(s.interval.count() >= 0, "interval must be >= 0 ms (0 = back to back)");
    require(s.settle_frames >= 0, "settle_frames must be >= 0");
    require(s.trigger_spacing.count() >= 0, "trigger_spacing must be >= 0 ms");
    require(s.stationary_is_moving == 0 || s.stationary_is_moving == 1,
            "stationary_is_moving must be 0 or 1");
    require(std::isfinite(s.heading_tolerance_deg) && s.heading_tolerance_deg >= 0.0 &&
                s.heading_tolerance_deg < 180.0,
            "heading_tolerance_deg must be in [0, 180)");
    require(std::isfinite(s.arrival_tolerance_deg) && s.arrival_tolerance_deg > 0.0 &&
                s.arrival_tolerance_deg <= 180.0,
            "arrival_tolerance_deg must be in (0, 180]");
    require(s.stable_samples >= 1, "stable_samples must be >= 1");
    s.stop_delay = std::max(s.stop_delay, kMinStopDelay);
    require(s.stop_timeout > s.stop_delay,
            "stop_timeout must be longer than stop_delay (at least 100 ms)");
    require(s.resume_after.count() >= 0, "resume_after must be >= 0 ms (0 = never)");
    require(s.kept_frame_wait.count() >= 0, "kept_frame_wait must be >= 0 ms (0 = no wait)");
    require(s.backlog_wait.count() >= 0, "backlog_wait must be >= 0 ms (0 = never wait)");
    require(s.rest_line_max_age.count() >= 0,
            "rest_line_max_age must be >= 0 ms (0 = a line after the last kept trigger)");
    (void)SweepPlan(s.plan);  // throws for a plan without stops, a negative dwell, ...
    return s;
}

Millis kept_frame_wait(const std::vector<CameraConfig>& cameras, int settle_frames) {
    constexpr Millis kMargin{1000};  // the frame's hand-over and the post to the control loop
    const std::vector<CameraConfig> used = cameras.empty() ? std::vector<CameraConfig>(1) : cameras;
    Millis longest{0};
    for (const CameraConfig& c : used) {
        // A camera serves its triggers in order: the settle frames may still be queued.
        const long grabs = std::max(0, settle_frames) + 1L + std::max(0, c.frame_retries);
        longest = std::max(longest, Millis(grabs * c.frame_timeout_ms));
    }
    return longest + kMargin;
}

}  // namespace fg
