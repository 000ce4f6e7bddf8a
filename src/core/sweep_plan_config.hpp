#pragma once
// From the configuration to the sweep plan and travel settings, and the checks that
// span keys ([sweep] plan = headings needs stops; on a limited mount every stop must be
// reachable). Pure.

#include <optional>
#include <string>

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

/// The first cross-key problem, naming the keys and what is allowed; nullopt when fine.
std::optional<std::string> sweep_config_problem(const Config& c);

}  // namespace fg
