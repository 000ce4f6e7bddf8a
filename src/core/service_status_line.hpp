#pragma once
// The one line a person sees in `systemctl status firegimbal` (sd_notify
// STATUS=): what the tower is doing and the last thing that went wrong, built
// from the same StatusReport the MQTT Status carries. Pure.
//
//   sweep, heading 123.4, 42 saved, 0 failed, 1 dropped, serial open, cameras 3/3,
//   broker connected; last error: camera RGB: frame timeout

#include <cstddef>
#include <string>
#include <string_view>

#include "core/messages.hpp"

namespace fg {

/// Longest line sent; systemd shows it in one row, so a long last_error is cut
/// (with "...") rather than flooding the status view.
inline constexpr std::size_t kServiceStatusMaxBytes = 400;

/// `note` (may be empty) goes first: "watchdog pings withheld: ...", "stopping".
/// Control characters (a newline in an error) become spaces: STATUS= is one line.
std::string service_status_line(const StatusReport& s, std::string_view note = {});

}  // namespace fg
