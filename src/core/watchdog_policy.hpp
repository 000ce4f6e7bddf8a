#pragma once
// Whether the daemon may tell systemd's watchdog that it is alive
// (sd_notify WATCHDOG=1). The ping is a timer on the control loop, so a loop
// that is blocked or spinning in one handler sends none; on top of that the
// loop counts as healthy only while the encoder pool makes progress: frames
// waiting in its queues while no frame has been saved or failed for
// `encoder_stall` means every worker is stuck (a hung encode, a write stuck in
// the kernel), and a restart is the one thing that can clear it. An idle pool
// (nothing waiting) is healthy however long it idles. What a restart cannot
// fix — a broker that is down, a camera or serial cable that is unplugged —
// never withholds the ping: the daemon reports those in Status and waits.
// Pure: time is passed in. Control thread only.

#include <cstddef>
#include <optional>
#include <string>

#include "core/time.hpp"

namespace fg {

struct WatchdogSettings {
    Millis interval;  ///< WATCHDOG_USEC: systemd's limit between pings
    Millis encoder_stall{std::chrono::minutes(5)};  ///< frames waiting, none finished this long
};

class WatchdogPolicy {
  public:
    WatchdogPolicy(WatchdogSettings settings, TimePoint now);

    /// How often to ping: half the interval (sd_watchdog_enabled(3) advises it), at least 1 ms.
    Millis ping_period() const;
    /// A frame was saved or failed: the encoder is moving.
    void on_encoder_progress(TimePoint now);
    /// At a ping tick: nullopt = healthy, ping; otherwise why the ping is withheld.
    std::optional<std::string> verdict(std::size_t frames_waiting, TimePoint now);

  private:
    WatchdogSettings settings_;
    TimePoint last_progress_;  ///< last finished frame, or last time nothing was waiting
};

}  // namespace fg
