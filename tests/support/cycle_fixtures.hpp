#pragma once
// Test support: the capture-cycle inputs that the unit tests of CaptureCycle,
// CaptureDriver, the sweep plan and back-pressure all start from.

#include "core/cycle_settings.hpp"
#include "core/telemetry.hpp"

namespace fg::test {

/// A gimbal at rest at `hdg`, in the firmware's polarity (stationary_is_moving = 1).
inline MotorTelemetry stationary_at(double hdg) {
    MotorTelemetry t;
    t.hdg = hdg;
    t.is_moving = 1;
    return t;
}

/// Cycles back to back with one kept trigger each, stationary on the first sample after
/// the 100 ms stop delay: interval 0, no settle frames or spacing, stable_samples 1,
/// stop_timeout 30 s. Tests change what they are about.
inline CycleSettings one_trigger_cycles() {
    CycleSettings s;
    s.interval = Millis(0);
    s.settle_frames = 0;
    s.trigger_spacing = Millis(0);
    s.stable_samples = 1;
    s.stop_delay = Millis(100);
    s.stop_timeout = Millis(30000);
    return s;
}

}  // namespace fg::test
