#pragma once
// The stationary rule of DESIGN.md 2.3 (docs/capture-cycle.md "Stationary"), apart from
// the stop delay, which the capture cycle times itself. Pure.

#include <deque>
#include <optional>

#include "core/cycle_settings.hpp"
#include "core/telemetry.hpp"

namespace fg {

/// True when `last` says stationary by its is_moving flag, the last stable_samples
/// `headings` lie within heading_tolerance_deg of each other (circularly) and, for a
/// cycle that drove to a `commanded` heading (kd), the newest of `headings` lies within
/// arrival_tolerance_deg of it: a controller that has not started the move yet
/// still reports the old heading at rest, and that is not where the frames belong.
bool is_stationary(const std::deque<double>& headings, const MotorTelemetry& last,
                   const std::optional<double>& commanded, const CycleSettings& s);

}  // namespace fg
