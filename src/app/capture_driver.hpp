#pragma once
// Runs the pure CaptureCycle on the control loop: feeds it telemetry, mode
// changes and time, carries out its actions, and arms exactly one timer for
// its next deadline (no polling).
//
// Threads: every method and hook runs on the io_context's thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/capture_cycle.hpp"

namespace fg {

class CaptureDriver {
  public:
    struct Hooks {
        std::function<void(const std::string& line)> send_line;
        /// Trigger every camera; tag.unix_ms is stamped with the wall clock.
        std::function<void(const TriggerTag& tag)> trigger_all;
        std::function<void(std::uint64_t cycle)> on_finished;
        std::function<void(std::uint64_t cycle, const std::string& reason)> on_aborted;
    };

    CaptureDriver(boost::asio::io_context& io, CycleSettings settings, Hooks hooks);

    void start(ControlMode mode, std::optional<double> target_deg);
    void on_telemetry(const MotorTelemetry& t);
    void set_mode(ControlMode mode, std::optional<double> target_deg);
    /// One capture cycle now, whatever the mode (the `capture` command).
    void capture_now();
    void stop();
    bool running() const { return running_; }

    const CaptureCycle& cycle() const { return cycle_; }

  private:
    void execute(const Actions& actions);
    void rearm();
    void on_timer();

    CaptureCycle cycle_;
    Hooks hooks_;
    boost::asio::steady_timer timer_;
    bool running_ = false;
};

}  // namespace fg
