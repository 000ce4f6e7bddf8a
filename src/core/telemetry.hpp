#pragma once
// One decoded telemetry line of the motor controller (docs/serial-protocol.md).

#include <cstdint>

namespace fg {

/// The eleven values of a telemetry line, under their protocol names. The integers are
/// held as int64 but the codec accepts only the ranges of its wire-format table
/// (core/telemetry_codec.hpp): Xenc/Xerr fit an int32, so |Xerr| never overflows.
struct MotorTelemetry {
    std::int64_t Xenc = 0;            ///< encoder position, counts
    std::int64_t Xerr = 0;            ///< position error, counts
    std::int64_t sgt_val = 0;         ///< StallGuard value
    int sgt_stat = 0;                 ///< 1 = stall detected
    int is_moving = 0;                ///< motion flag; polarity is [motion] stationary_is_moving
    std::int64_t control_status = 0;  ///< controller state code
    double hdg = 0.0;                 ///< heading, degrees [0, 360]
    int deviation_warn = 0;           ///< 1 = position deviation
    double humid = 0.0;               ///< relative humidity, %
    double temp = 0.0;                ///< temperature, degrees C
    std::int64_t fan_pwm = 0;         ///< fan duty, controller units

    bool operator==(const MotorTelemetry&) const = default;
};

}  // namespace fg
