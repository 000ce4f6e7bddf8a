#pragma once
// The texts the capture cycle puts into its abort reasons (core/capture_cycle).
// Pure.

#include <optional>
#include <string>

#include "core/cycle_settings.hpp"
#include "core/telemetry.hpp"
#include "core/time.hpp"

namespace fg {

/// "sweep", "pause", "point 123.4 deg".
std::string describe_mode(ControlMode mode, const std::optional<double>& target);

/// Why a stop timed out: the timeout, the commanded heading of a kd leg (none for `p`)
/// and the last heading and is_moving seen; `no_samples`: no telemetry arrived since
/// the stop request.
std::string stop_timeout_reason(Millis timeout, bool no_samples,
                                const std::optional<MotorTelemetry>& last,
                                const std::optional<double>& commanded = std::nullopt);

}  // namespace fg
