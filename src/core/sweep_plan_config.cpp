#include "core/sweep_plan_config.hpp"

#include <cmath>

#include "core/sweep_plan_travel.hpp"

namespace fg {

SweepPlanSettings sweep_plan_settings(const Config& c) {
    SweepPlanSettings s;
    s.kind = c.sweep.plan;
    s.stops = c.sweep.count > 0 ? stepped_stops(c.sweep.start_deg, c.sweep.step_deg, c.sweep.count)
                                : c.sweep.headings;
    s.dwell_s = c.sweep.dwell_s;
    s.captures = c.sweep.captures;
    return s;
}

TravelSettings travel_settings(const Config& c) {
    return TravelSettings{c.motion.travel, c.motion.limit_min_deg, c.motion.limit_max_deg};
}

HealthSettings health_settings(const Config& c) {
    HealthSettings h;
    h.stationary_is_moving = c.motion.stationary_is_moving;
    h.stale_after = Millis(std::llround(c.health.telemetry_stale_s * 1000.0));
    h.xerr_max = c.health.xerr_max;
    h.clear_samples = c.health.clear_samples;
    h.temp_max_c = c.health.temp_max_c;
    h.humid_max_pct = c.health.humid_max_pct;
    h.fan_max_pwm = c.health.fan_max_pwm;
    return h;
}

std::optional<std::string> sweep_config_problem(const Config& c) {
    const SweepPlanSettings plan = sweep_plan_settings(c);
    if (plan.kind == SweepKind::Headings && plan.stops.empty()) {
        return "[sweep] plan = headings needs stops: set headings (e.g. 0, 90, 180, 270) or "
               "count > 0 with start_deg and step_deg";
    }
    if (c.sweep.count > 0 && c.sweep.step_deg == 0.0) {
        return "[sweep] step_deg = 0 with count > 0 visits one heading: allowed a non-zero step";
    }
    const TravelSettings travel = travel_settings(c);
    for (const SweepStop& stop : plan.stops) {
        if (auto why = unreachable_reason(stop.heading_deg, travel)) {
            return "[sweep] " + *why + " ([motion] limit_min_deg/limit_max_deg)";
        }
    }
    if (c.capture.target_heading) {
        if (auto why = unreachable_reason(*c.capture.target_heading, travel)) {
            return "[capture] target_heading: " + *why;
        }
    }
    return std::nullopt;
}

}  // namespace fg
