#pragma once
// Test support: the MotorHealth limits and the healthy telemetry line that the unit tests
// of its faults (motor_health_test) and of its messages (motor_health_messages_test) start
// from. Tests change what they are about.

#include <chrono>

#include "core/motor_health.hpp"
#include "core/telemetry.hpp"

namespace fg::test {

/// Stale after 1 s, xerr 100, cleared after 3 good lines, 50 °C, 80 %, fan 200.
inline HealthSettings health_limits() {
    using namespace std::chrono_literals;
    HealthSettings s;
    s.stale_after = 1000ms;
    s.xerr_max = 100;
    s.clear_samples = 3;
    s.temp_max_c = 50.0;
    s.humid_max_pct = 80.0;
    s.fan_max_pwm = 200;
    return s;
}

/// A line inside every limit, stationary in the firmware's polarity (is_moving 1).
inline MotorTelemetry healthy_line() {
    MotorTelemetry t;
    t.is_moving = 1;
    t.temp = 25.0;
    t.humid = 40.0;
    t.fan_pwm = 50;
    return t;
}

}  // namespace fg::test
