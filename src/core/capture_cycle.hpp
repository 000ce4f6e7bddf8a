#pragma once
// The capture cycle of DESIGN.md 2.4 as a pure state machine: it is given
// telemetry, control changes and the time, and answers with actions for the
// app to carry out (send a motor command, trigger every camera, report).
//
//   Waiting --(interval due)--> Stopping --(stationary)--> Triggering --(kept trigger)-->
//      ^                           |  stop_timeout,                                      |
//      |                           |  command not sent                                   |
//      +---------- aborted --------+           Collecting --(every kept frame answered, |
//      +------------------------------------------------- or kept_frame_wait)  <--------+
//
// Collecting keeps the gimbal where the kept frames were triggered until every camera
// that took the kept trigger answered (core/kept_frame_wait.hpp): a camera re-triggering
// a missing kept frame still shoots the heading its tag names.
//
// In sweep mode the SweepPlan says where each cycle stops (`p`, or `kd<h>` of the next
// configured heading, dwell and captures per heading); on a limited mount a move is sent
// as several `kd` legs (core/sweep_plan_travel.hpp). A hold (set_hold: homing, a motor
// fault) aborts the running cycle and starts none until released. resume_after returns
// a pointed gimbal to the sweep.
//
// Stationary means: is_moving == stationary_is_moving, the last stable_samples
// headings received after the stop request lie within heading_tolerance_deg
// (circularly), a kd leg's gimbal rests within arrival_tolerance_deg of the
// commanded heading, and at least stop_delay_ms have passed since the stop request
// (core/stationary_rule.hpp). A cycle at the heading of the last one, with the gimbal
// provably at rest since (core/rest_watch.hpp), sends no stop request and triggers on
// the next telemetry line that still holds the rest ([motion] reuse_rest).
// docs/capture-cycle.md has the full rules and a timeline.
//
// Threading: not thread-safe and never calls back; the app's control thread owns
// it, feeds it events and arms one timer at next_deadline().

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/backlog_wait.hpp"
#include "core/cycle_settings.hpp"
#include "core/frame.hpp"
#include "core/kept_frame_wait.hpp"
#include "core/motor_command.hpp"
#include "core/rest_watch.hpp"
#include "core/sweep_plan.hpp"
#include "core/sweep_plan_travel.hpp"
#include "core/telemetry.hpp"
#include "core/time.hpp"

namespace fg {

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
    /// Cameras whose kept frame had not answered by kept_frame_wait; empty normally.
    std::vector<std::string> missing;
};
struct CycleAborted {
    std::uint64_t cycle;
    std::string reason;
    bool stop_timeout = false;  ///< the gimbal was not stationary within stop_timeout
};
/// resume_after expired: the machine is back in sweep mode.
struct ResumedSweep {};
}  // namespace action

using CaptureAction = std::variant<action::SendCommand, action::Trigger, action::CycleFinished,
                                   action::CycleAborted, action::ResumedSweep>;
using Actions = std::vector<CaptureAction>;

class CaptureCycle {
  public:
    enum class Phase { Waiting, Stopping, Triggering, Collecting };

    /// Throws std::invalid_argument naming a setting outside its range (a start-up
    /// error); a stop_delay under 100 ms is raised to 100 ms (DESIGN.md 2.3).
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

    /// The cameras that took the kept trigger of `cycle` (right after the Trigger action).
    Actions on_kept_triggered(std::uint64_t cycle, const std::vector<std::string>& cameras,
                              TimePoint now);
    /// `camera`'s kept frame of `cycle` arrived, or failed after its retries.
    Actions on_kept_answered(std::uint64_t cycle, const std::string& camera, TimePoint now);
    /// `camera` went offline: none of its kept frames will come.
    Actions on_camera_gone(const std::string& camera, TimePoint now);
    /// A SendCommand could not be sent (the serial port is closed): a failed move. The
    /// cycle is aborted and the next one starts no sooner than kSendRetry from now.
    Actions on_send_failed(const std::string& reason, TimePoint now);
    static constexpr Millis kSendRetry{1000};

    /// The encoder backlog is over its mark (core/backlog_wait.hpp): a due cycle waits,
    /// up to settings().backlog_wait; back under it, the due cycle starts.
    Actions set_encoder_backlog(bool over, TimePoint now);
    const BacklogWait& backlog() const { return backlog_; }

    /// When on_tick wants to be called next; nullopt when only events matter.
    std::optional<TimePoint> next_deadline() const;

    /// The `capture` command: a cycle as soon as possible (at once while waiting,
    /// right after the running one otherwise), in any mode. In pause mode no motor
    /// command is sent: the cycle waits for stationary where the gimbal stands.
    Actions capture_now(TimePoint now);
    /// Hold (true): abort the running cycle with `reason` and start none; the mode and
    /// the plan are kept. Release (false): the next cycle starts at once (unless paused).
    Actions set_hold(bool held, const std::string& reason, TimePoint now);

    /// A motor command the cycle did not send (an operator's raw line, homing) or a serial
    /// reopen: the gimbal's rest is not proven any more (docs/capture-cycle.md, Rest
    /// reuse), and the next cycle, or one waiting on the rest, sends its stop request.
    Actions break_rest(TimePoint now);
    const RestWatch& rest() const { return rest_; }

    /// Live reload (SIGHUP): `settings` apply from the next cycle on (now, when none
    /// runs); a changed sweep plan starts again at its first stop. Throws like the
    /// constructor, before changing anything.
    Actions reconfigure(CycleSettings settings, TimePoint now);

    Phase phase() const { return phase_; }
    ControlMode mode() const { return mode_; }
    std::optional<double> target() const { return target_; }
    /// Where the gimbal is being sent: the point target, the plan's heading in a headings
    /// sweep, nullopt for a firmware sweep or pause.
    std::optional<double> goal() const;
    bool held() const { return held_; }
    /// When resume_after returns the gimbal to the sweep; nullopt when it will not.
    std::optional<TimePoint> resume_at() const { return resume_at_; }
    const SweepPlan& plan() const { return plan_; }
    std::uint64_t cycle() const { return cycle_; }
    const std::optional<MotorTelemetry>& last_telemetry() const { return last_; }
    /// The settings in force (stop_delay raised to the 100 ms minimum).
    const CycleSettings& settings() const { return s_; }

  private:
    void advance(TimePoint now, Actions& out);
    void change_mode(ControlMode mode, std::optional<double> target_deg, TimePoint now,
                     Actions& out);
    bool resume_due(TimePoint now) const;
    void request_stop(double goal, TimePoint now, Actions& out);
    void send_first_leg(double goal, Actions& out);
    bool next_leg(TimePoint now, Actions& out);
    bool try_start(TimePoint now, Actions& out);
    bool check_stop(TimePoint now, Actions& out);
    bool check_rest(TimePoint now, Actions& out);
    bool begin_triggers(TimePoint now);
    bool fire_due_trigger(TimePoint now, Actions& out);
    bool check_collected(TimePoint now, Actions& out);
    void begin_cycle(TimePoint now, Actions& out);
    void end_cycle(TimePoint now, std::optional<TimePoint> due = std::nullopt);
    TimePoint due_after_capture(TimePoint now);
    void abort_cycle(std::string reason, Actions& out, bool stop_timeout = false);
    bool can_start() const;
    bool stationary() const;
    /// The heading of the leg under way (kd), or none for `p` and a paused capture_now.
    std::optional<double> commanded_heading() const;

    CycleSettings s_;
    Phase phase_ = Phase::Waiting;
    ControlMode mode_ = ControlMode::Pause;
    std::optional<double> target_;
    std::uint64_t cycle_ = 0;
    std::optional<MotorTelemetry> last_;
    bool started_ = false;
    TimePoint last_now_{};                 // latest time seen: tells whether stop_delay was checked
    std::optional<TimePoint> next_start_;  // Waiting: when the next cycle is due; none = paused
    TimePoint cycle_started_{};            // interval is measured start to start
    TimePoint stop_requested_{};
    std::deque<double> samples_;  // headings since the stop request, last stable_samples
    int next_trigger_index_ = 0;
    TimePoint next_trigger_at_{};
    bool run_next_at_once_ = false;  // a change or capture arrived mid-cycle
    SweepPlan plan_;
    ControlMode cycle_mode_ = ControlMode::Pause;  // the mode the running cycle started in
    std::uint64_t requests_ = 0;                   // stop requests sent (legs included)
    std::deque<double> legs_;                      // kd targets still to send, front = current
    bool held_ = false;
    std::optional<TimePoint> resume_at_;
    std::optional<TimePoint> arrived_at_;   // first rest at the current plan stop (dwell)
    KeptFrameWait kept_;                    // Collecting: the kept frames still awaited
    BacklogWait backlog_;                   // Waiting: a due cycle held by the encoders
    RestWatch rest_;                        // whether the gimbal provably stayed at rest
    bool reusing_ = false;                  // Stopping without a stop request (rest reuse)
    std::optional<CycleSettings> pending_;  // reconfigure() mid-cycle: for the next one
    void apply_pending();
};

}  // namespace fg
