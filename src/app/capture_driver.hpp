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

#include "core/capture_cycle.hpp"
#include "core/motor_health.hpp"

namespace fg {

class CaptureDriver {
  public:
    struct Hooks {
        std::function<void(const std::string& line)> send_line;
        /// Trigger every camera; tag.unix_ms is stamped with the wall clock.
        std::function<void(const TriggerTag& tag)> trigger_all;
        std::function<void(std::uint64_t cycle)> on_finished;
        std::function<void(std::uint64_t cycle, const std::string& reason)> on_aborted;
        /// resume_after expired: back in sweep mode. May be empty.
        std::function<void()> on_resumed;
        /// A fault or warning raised or cleared (already logged). May be empty.
        std::function<void(const HealthEvent& e)> on_health;
        /// Trust regained and [health] rehome_on_recovery: run homing now (the driver
        /// keeps capture held until set_homing_hold(false)). May be empty.
        std::function<void()> rehome;
    };

    CaptureDriver(boost::asio::io_context& io, CycleSettings settings, HealthSettings health,
                  Hooks hooks);

    void start(ControlMode mode, std::optional<double> target_deg);
    void on_telemetry(const MotorTelemetry& t);
    void set_mode(ControlMode mode, std::optional<double> target_deg);
    /// One capture cycle now, whatever the mode (the `capture` command).
    void capture_now();
    /// Homing holds capture from true to false (works before start()).
    void set_homing_hold(bool held);
    void set_rehome_on_recovery(bool on) { rehome_on_recovery_ = on; }
    /// A hold the daemon decides ("no camera online"); empty releases it. Works
    /// before start(). hold_reason() names homing and faults first.
    void set_daemon_hold(std::string reason);
    void stop();

    const CaptureCycle& cycle() const { return cycle_; }
    const MotorHealth& health() const { return health_; }
    /// Why capture is held: "homing", "fault: stall, deviation", the daemon's reason
    /// ("no camera online"); empty when it is not.
    std::string hold_reason() const;

  private:
    void execute(const Actions& actions);
    void handle(const HealthEvents& events);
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
};

}  // namespace fg
