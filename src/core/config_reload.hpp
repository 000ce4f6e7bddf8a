#pragma once
// SIGHUP (issue 10 item 6): what a re-read configuration changes, key by key.
// Live keys (intervals, motion, sweep plan, health thresholds, homing wait,
// JPEG XL settings, status interval, command age, clock, metrics, log level)
// are applied by the daemon at the next cycle; the rest (serial port, cameras,
// broker and its credentials, tower name, storage root, outbox, queue depth,
// encoder threads, the simulator, the start-up mode) need a restart: they are
// named in Status `reload.restart_needed` and the running values stay.
//
// Every key of the table (core/config_keys*.cpp) is classified here; a unit
// test fails for a key that is not, so a new key cannot be forgotten.
//
// Pure: the app reads and checks the file (the start-up path) and applies.

#include <string>
#include <vector>

#include "core/config.hpp"

namespace fg {

enum class ReloadKind { Live, Restart };

struct ReloadPlan {
    std::vector<std::string> live;  ///< "capture.interval_s": changed, applied live
    std::vector<std::string>
        restart_needed;  ///< "serial.device", "camera.RGB": changed, not applied
    bool changed() const { return !live.empty() || !restart_needed.empty(); }
};

/// The keys whose values differ between `running` and `next`, in table order;
/// a camera added, removed or changed is "camera.NAME".
ReloadPlan plan_reload(const Config& running, const Config& next);

/// How `id` ("capture.interval_s") is reloaded; nullopt for a key not classified.
std::optional<ReloadKind> reload_kind(const std::string& id);

/// `next` with every restart-only key put back to `running`'s value: the
/// configuration the daemon runs after a reload.
Config merge_live(const Config& running, const Config& next);

}  // namespace fg
