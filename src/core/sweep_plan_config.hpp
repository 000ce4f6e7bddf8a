#pragma once
// From the configuration to the sweep plan, travel and health settings. Pure; the
// checks that span these keys are in core/config_check.

#include "core/config.hpp"
#include "core/motor_health.hpp"
#include "core/sweep_plan.hpp"

namespace fg {

/// [sweep]: the stops are start/step/count when count > 0, else the headings list.
SweepPlanSettings sweep_plan_settings(const Config& c);
/// [motion] travel, limit_min_deg, limit_max_deg.
TravelSettings travel_settings(const Config& c);
/// [health] and [motion] stationary_is_moving.
HealthSettings health_settings(const Config& c);

}  // namespace fg
