#pragma once
// What the daemon tells systemd, and when (Type=notify, WatchdogSec=):
//   READY=1   once the serial link and every camera answered once
//             (core/service_readiness), with the first STATUS=;
//   STATUS=   the line `systemctl status` shows (core/service_status_line),
//             every status interval;
//   WATCHDOG=1 every WATCHDOG_USEC / 2 from a timer on the control loop, and
//             only while core/watchdog_policy calls the loop healthy, so a
//             blocked loop or a wedged encoder gets the daemon restarted;
//   STOPPING=1 when shutdown begins.
// Disabled (no timer, no message) when no service manager started the daemon
// (Settings::enabled false: NOTIFY_SOCKET unset).
//
// Threads: every method, hook and timer runs on the io_context's thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/messages.hpp"
#include "core/rate_limiter.hpp"
#include "core/service_readiness.hpp"
#include "core/watchdog_policy.hpp"

namespace fg {

class ServiceReporter {
  public:
    struct Hooks {
        /// Sends sd_notify assignments; returns the error text (nullopt: sent).
        std::function<std::optional<std::string>(const std::string& assignments)> notify;
        std::function<StatusReport()> status;
        /// Frames waiting in the encoder pool's queues now.
        std::function<std::size_t()> frames_waiting;
    };
    struct Settings {
        bool enabled = false;
        std::vector<std::string> parts;  ///< must answer before READY=1
        Millis ready_patience{std::chrono::seconds(30)};
        Millis status_interval{std::chrono::seconds(30)};
        std::optional<Millis> watchdog_interval;  ///< WATCHDOG_USEC; nullopt: no watchdog
        Millis encoder_stall{std::chrono::minutes(5)};
    };

    ServiceReporter(boost::asio::io_context& io, Settings settings, Hooks hooks);

    /// Arms the timers (the loop is about to run); READY=1 at once if nothing is awaited.
    void start();
    /// A part's first state report ("serial", "camera RGB"); later ones change nothing.
    void part_answered(std::string_view part);
    /// A frame was saved or failed.
    void encoder_progress();
    /// A reload changed [mqtt] status_interval_s: the STATUS= lines follow it from now.
    void set_status_interval(Millis interval);
    /// STOPPING=1; no timer fires after this.
    void stopping();

  private:
    void maybe_ready();
    void send_status();
    void arm_status_timer();
    void arm_watchdog_timer();
    void arm_ready_timer();
    void watchdog_tick();
    void send(const std::string& assignments);
    std::string note() const;

    Settings settings_;
    Hooks hooks_;
    boost::asio::steady_timer ready_timer_;
    boost::asio::steady_timer status_timer_;
    boost::asio::steady_timer watchdog_timer_;
    ServiceReadiness readiness_;
    std::optional<WatchdogPolicy> watchdog_;
    std::optional<std::string> withheld_;  ///< why pings are withheld now
    RateLimiter send_errors_{std::chrono::minutes(1)};
    bool started_ = false;
    bool stopping_ = false;
};

}  // namespace fg
