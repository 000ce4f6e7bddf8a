#pragma once
// The capture cycle of DESIGN.md 2.4 as a pure state machine: it is given
// telemetry, control changes and the time, and answers with actions for the
// app to carry out (send a motor command, trigger every camera, report).
//
//   Waiting --(interval due)--> Stopping --(stationary)--> Triggering --(last trigger)--> Waiting
//                                  |  stop_timeout                                       ^
//                                  +--------------------- aborted ------------------------+
//
// Stationary means: is_moving == stationary_is_moving, the last stable_samples
// headings received after the stop request lie within heading_tolerance_deg
// (circularly), and at least stop_delay_ms have passed since the stop request.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/frame.hpp"
#include "core/motor_command.hpp"
#include "core/telemetry.hpp"
#include "core/time.hpp"

namespace fg {

enum class ControlMode { Sweep, Point, Pause };

struct CycleSettings {
    Millis interval{10000};     ///< between cycle starts; 0 = back to back
    int settle_frames = 3;      ///< triggers dropped before the kept one
    Millis trigger_spacing{400};
    int stationary_is_moving = 1;
    double heading_tolerance_deg = 0.2;
    int stable_samples = 3;
    Millis stop_delay{100};     ///< never trigger sooner after the stop request
    Millis stop_timeout{30000};
};

namespace action {
struct SendCommand {
    MotorCommand command;
};
/// Trigger every camera once, now. tag.unix_ms is left 0 for the app to stamp.
struct Trigger {
    TriggerTag tag;
};
struct CycleFinished {
    std::uint64_t cycle;
};
struct CycleAborted {
    std::uint64_t cycle;
    std::string reason;
};
}  // namespace action

using CaptureAction =
    std::variant<action::SendCommand, action::Trigger, action::CycleFinished, action::CycleAborted>;
using Actions = std::vector<CaptureAction>;

class CaptureCycle {
public:
    enum class Phase { Waiting, Stopping, Triggering };

    explicit CaptureCycle(CycleSettings settings);

    /// Begin operating in `mode`; the first cycle starts at once unless paused.
    Actions start(ControlMode mode, std::optional<double> target_deg, TimePoint now);
    Actions on_telemetry(const MotorTelemetry& t, TimePoint now);
    /// Call when next_deadline() has passed (or any time: it is idempotent).
    Actions on_tick(TimePoint now);
    /// ControlCode / TargetHDG / point / sweep / pause. Mid-stop: re-stop at once
    /// with the new mode; mid-trigger: the sequence completes, then the next
    /// cycle starts at once; while waiting: the next cycle starts at once.
    Actions set_mode(ControlMode mode, std::optional<double> target_deg, TimePoint now);

    /// When on_tick wants to be called next; nullopt when only events matter.
    std::optional<TimePoint> next_deadline() const;

    Phase phase() const { return phase_; }
    ControlMode mode() const { return mode_; }
    std::optional<double> target() const { return target_; }
    std::uint64_t cycle() const { return cycle_; }
    const std::optional<MotorTelemetry>& last_telemetry() const { return last_; }

private:
    // Implementation state: see capture_cycle.cpp.
    CycleSettings s_;
    Phase phase_ = Phase::Waiting;
    ControlMode mode_ = ControlMode::Pause;
    std::optional<double> target_;
    std::uint64_t cycle_ = 0;
    std::optional<MotorTelemetry> last_;
    bool started_ = false;
    std::optional<TimePoint> next_start_;
    TimePoint stop_requested_{};
    std::vector<double> samples_since_stop_;
    int next_trigger_index_ = 0;
    TimePoint next_trigger_at_{};
    bool restart_after_trigger_ = false;
};

}  // namespace fg
