#pragma once
// fg-soak: what the restart faults must show (docs/reliability.md, Soak). Pure.
//
//   term_homing          before the SIGTERM: a Status with `homing.active` true and
//                        `homing.wait_until` set (the sequence waits for the axis), so
//                        the signal lands in the homing wait; after it, the daemon's log
//                        shows "homing: cancelled" once more than before
//   broker_down_restart  the daemon started again while the broker is down: images it
//                        saved (file names in Unix ms) after its start, before the broker
//                        came back, so it captured without a broker from its first moment

#include <cstddef>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>

#include "core/time.hpp"

namespace fg::soak {

/// Homing is running and waiting for the axis.
bool shows_homing_wait(const nlohmann::json& status);
/// How often the daemon's log says "homing: cancelled".
std::size_t homings_cancelled(std::string_view daemon_log);
/// The images among `ids` (`<tower>/<camera>/<ms>.jxl`) named `since_ms` or later.
std::size_t images_since(const std::set<std::string>& ids, UnixMs since_ms);

}  // namespace fg::soak
