#pragma once
// The operator's standing orders and what each operator input makes of them,
// as a pure policy: the daemon hands it a ControlCode/TargetHDG message or a
// point/sweep/pause/capture/init command and carries out the ControlAction it
// answers (the shape of core/capture_cycle.hpp).
//
// State: the ControlCode (0 sweep, 1 point), the TargetHDG, an operator `pause`
// (until the next point, sweep or ControlCode), whether resume_after has returned a pointed gimbal
// to the sweep, whether homing runs, and the last payload seen on each plain topic.
//
//   input                          effect
//   ControlCode c (fresh)          code = c; pause and resumed-sweep cleared; SetMode
//   TargetHDG h (fresh)            target = h; resumed-sweep cleared; SetMode
//   either, retained, same payload Nothing: the broker's redelivery on every reconnect
//                                  of the order already seen must not undo a later Command
//   either, retained, new payload  a standing order: applied as fresh, unless it
//                                  equals the state in force (Nothing)
//   point h                        code 1, target h, pause and resumed-sweep cleared
//   sweep                          code 0, pause and resumed-sweep cleared
//   pause                          paused until the next point/sweep/ControlCode
//   resume_due()                   resume_after expired: sweep until the next point,
//                                  ControlCode or TargetHDG
//   capture / init while homing    Refused
//
// A fresh (not retained) message acts even when its value is unchanged: after a
// `pause`, ControlCode 0 resumes the sweep; after resume_after, the same
// TargetHDG points again. Bad payloads and unreachable headings are Refused and
// change nothing. No clock: the resume_after timer lives in CaptureCycle.
//
// Threading: not thread-safe; the daemon's control thread owns it.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "core/capture_cycle.hpp"
#include "core/config.hpp"
#include "core/operator_command.hpp"
#include "core/sweep_plan_travel.hpp"

namespace fg {

struct OperatorSettings {
    int control_code = 0;                  ///< [capture] control_code at start
    std::optional<double> target_heading;  ///< [capture] target_heading at start
    TravelSettings travel;                 ///< where the mount can point
};

/// [capture] control_code and target_heading, the [motion] travel limits.
OperatorSettings operator_settings(const Config& c);

namespace control {
/// Already so: nothing to do.
struct Nothing {};
/// Operate in this mode from now on (CaptureDriver::set_mode).
struct SetMode {
    ControlMode mode;
    std::optional<double> target;
};
/// One capture cycle now (the `capture` command).
struct CaptureNow {};
/// Run the endstop-finding sequence (the `init` command).
struct StartHoming {};
/// Refused; nothing changed. `error` names what was wrong and what is allowed.
struct Refused {
    std::string error;
};
}  // namespace control

using ControlAction = std::variant<control::Nothing, control::SetMode, control::CaptureNow,
                                   control::StartHoming, control::Refused>;

class OperatorControl {
  public:
    explicit OperatorControl(OperatorSettings settings);

    /// A message on the plain ControlCode topic.
    ControlAction on_control_code(std::string_view payload, bool retained);
    /// A message on the plain TargetHDG topic.
    ControlAction on_target_heading(std::string_view payload, bool retained);

    ControlAction point(double heading_deg);
    ControlAction sweep();
    ControlAction pause();
    ControlAction capture() const;
    ControlAction init() const;

    /// resume_after expired (CaptureCycle's ResumedSweep): the pointed mode is over.
    void resume_due();
    /// Homing holds capture from started to finished.
    void homing_started() { homing_ = true; }
    void homing_finished() { homing_ = false; }
    bool homing() const { return homing_; }

    /// The mode the operator's orders ask for, and the point target.
    ControlMode mode() const;
    std::optional<double> target() const { return target_; }
    /// Status `mode`: "pause" while homing, else the cycle's own mode.
    const char* status_mode(ControlMode cycle_mode) const;

  private:
    /// A retained copy of the payload last seen on `topic`: a redelivery, not news.
    bool redelivered(const std::string& topic, std::string_view payload, bool retained);
    control::SetMode set_mode() const { return {mode(), target_}; }

    OperatorSettings s_;
    int code_;
    std::optional<double> target_;
    bool paused_ = false;         ///< `pause` until the next point/sweep/ControlCode
    bool resumed_sweep_ = false;  ///< resume_after returned a pointed gimbal to the sweep
    bool homing_ = false;
    std::map<std::string, std::string, std::less<>> last_payload_;  ///< per plain topic
};

}  // namespace fg
