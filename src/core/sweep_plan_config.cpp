#include "core/sweep_plan_config.hpp"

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
    h.stale_after = ms_from_seconds(c.health.telemetry_stale_s);
    h.xerr_max = c.health.xerr_max;
    h.clear_samples = c.health.clear_samples;
    h.temp_max_c = c.health.temp_max_c;
    h.humid_max_pct = c.health.humid_max_pct;
    h.fan_max_pwm = c.health.fan_max_pwm;
    return h;
}

}  // namespace fg
