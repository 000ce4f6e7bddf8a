#pragma once
// Runs the pure CaptureCycle and MotorHealth on the control loop: feeds them telemetry,
// mode changes and time, carries out the cycle's actions, holds capture while the
// gimbal's position cannot be trusted (a motor fault) or homing runs, and arms exactly
// one timer for the earlier of their deadlines (no polling).
//
// Threads: every method and hook runs on the io_context's thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/capture_cycle.hpp"
#include "core/cycle_timing.hpp"
#include "core/motor_health.hpp"

namespace fg {

class CaptureDriver {
  public:
    struct Hooks {
        /// Returns the error when the line was not sent (the serial port is closed).
        std::function<std::optional<std::string>(const std::string& line)> send_line;
        /// Trigger every camera; tag.unix_ms is stamped with the wall clock. Returns the
        /// cameras that took the trigger: for the kept one, the cycle then waits for
        /// each camera's answer (on_kept_answered / on_camera_gone).
        std::function<std::vector<std::string>(const TriggerTag& tag)> trigger_all;
        std::function<void(std::uint64_t cycle)> on_finished;
        std::function<void(std::uint64_t cycle, const std::string& reason)> on_aborted;
        /// resume_after expired: back in sweep mode. May be empty.
        std::function<void()> on_resumed;
        /// A fault or warning raised or cleared (already logged). May be empty.
        std::function<void(const HealthEvent& e)> on_health;
        /// Trust regained and [health] rehome_on_recovery: run homing now (the driver
        /// keeps capture held until set_homing_hold(false)). May be empty.
        std::function<void()> rehome;
        /// Whether the encoder queues are over their mark (core/backlog_wait.hpp): a due
        /// cycle then waits. May be empty (no back-pressure).
        std::function<bool()> encoder_over_mark;
    };

    CaptureDriver(boost::asio::io_context& io, CycleSettings settings, HealthSettings health,
                  Hooks hooks);

    void start(ControlMode mode, std::optional<double> target_deg);
    void on_telemetry(const MotorTelemetry& t);
    void set_mode(ControlMode mode, std::optional<double> target_deg);
    /// One capture cycle now, whatever the mode (the `capture` command).
    void capture_now();
    /// `camera` delivered its kept frame of `cycle`, or gave it up after its retries.
    void on_kept_answered(std::uint64_t cycle, const std::string& camera);
    /// An encoder worker took a frame off its queue: a waiting cycle may start now.
    void on_encoder_progress();
    /// `camera` went offline: the cycle stops waiting for its kept frame.
    void on_camera_gone(const std::string& camera);
    /// Homing holds capture from true to false (works before start()).
    void set_homing_hold(bool held);
    void set_rehome_on_recovery(bool on) { rehome_on_recovery_ = on; }
    /// Live reload: the cycle's settings from its next cycle on, the health thresholds
    /// from the next telemetry line on (both checked before anything changes).
    void reconfigure(CycleSettings settings, HealthSettings health);
    /// A hold the daemon decides ("no camera online"); empty releases it. Works
    /// before start(). hold_reason() names homing and faults first.
    void set_daemon_hold(std::string reason);
    /// A motor command sent past the cycle (an operator's raw line) or the serial port
    /// opened or closed: the gimbal's rest must be proven again (core/rest_watch.hpp).
    void break_rest();
    void stop();

    const CaptureCycle& cycle() const { return cycle_; }
    const MotorHealth& health() const { return health_; }
    /// Why capture is held: "homing", "fault: stall, deviation", the daemon's reason
    /// ("no camera online"); empty when it is not.
    std::string hold_reason() const;

  private:
    /// What an action batch leaves for the cycle to hear about once it is carried out.
    struct Followups {
        std::optional<std::string> timed_out;    ///< a stop timeout: a motor-health fault
        std::optional<std::string> send_failed;  ///< a motor command was not sent
        std::optional<std::pair<std::uint64_t, std::vector<std::string>>> kept;  ///< triggered
    };
    void execute(const Actions& actions);
    void apply(const CaptureAction& action, Followups& f);
    void handle(const HealthEvents& events);
    void refresh_backlog();
    void log_timing(std::uint64_t cycle);
    void update_hold();
    void rearm();
    void on_timer();

    CaptureCycle cycle_;
    HealthSettings health_settings_;
    MotorHealth health_;
    Hooks hooks_;
    boost::asio::steady_timer timer_;
    bool running_ = false;
    bool homing_hold_ = false;
    std::string daemon_hold_;  ///< set_daemon_hold's reason; empty: none
    bool rehome_on_recovery_ = false;
    int depth_ = 0;  // execute() nesting: rearm once, at the outermost
    // When the handler running now began (telemetry line, timer): "stationary" for timing_.
    std::optional<TimePoint> event_at_;
    CycleTiming timing_;  // one debug line per cycle (core/cycle_timing.hpp)
};

}  // namespace fg
