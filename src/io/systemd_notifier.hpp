#pragma once
// The service manager's notification socket (sd_notify(3), libsystemd): the
// one adapter that talks to systemd. Which messages to send, and when, is
// decided elsewhere (app/service_reporter, core/watchdog_policy).
//
// Started by systemd (Type=notify) the environment carries NOTIFY_SOCKET and,
// with WatchdogSec=, WATCHDOG_USEC (and WATCHDOG_PID). Started any other way
// NOTIFY_SOCKET is unset: active() is false and notify() does nothing.
// Threads: any thread may call it; the daemon calls it on the control loop.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace fg {

class SystemdNotifier {
  public:
    /// Reads NOTIFY_SOCKET and the watchdog variables of this process now.
    static SystemdNotifier from_environment();

    /// Whether there is a service manager to notify.
    bool active() const { return active_; }
    /// WATCHDOG_USEC when the watchdog is on for this process (WATCHDOG_PID unset or ours).
    std::optional<std::chrono::microseconds> watchdog_interval() const { return watchdog_; }

    /// Sends newline-separated assignments ("READY=1\nSTATUS=..."). Returns the error
    /// text when the socket refused it (nullopt: sent, or nothing to send to).
    std::optional<std::string> notify(std::string_view assignments) const;

  private:
    bool active_ = false;
    std::optional<std::chrono::microseconds> watchdog_;
};

}  // namespace fg
