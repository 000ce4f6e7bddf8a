#pragma once
// When the wall clock may name files (issue 10 item 5). A tower without an RTC
// boots in 1970 and steps forward when NTP syncs; files named then would sort
// before every real one and their CamEvents would carry nonsense timestamps.
//
// The clock is trusted when it reads at least [clock] earliest and, only with
// [clock] require_sync = true, the kernel says it is synchronised (adjtimex
// without STA_UNSYNC). require_sync is off by default: a tower with no NTP
// daemon (GPS time, a hand-set clock) reports STA_UNSYNC forever and would
// never capture under `hold`; a machine whose sync state cannot be read
// (adjtimex refused, e.g. by a seccomp filter) is then not trusted either.
//
// Pure: the app reads the clock (io/clock_reader) and passes the reading in.

#include <cstdint>
#include <optional>
#include <string>

#include "core/config.hpp"
#include "core/time.hpp"

namespace fg {

/// What the kernel says about NTP synchronisation.
enum class ClockSync { Synced, Unsynced, Unknown };

struct ClockReading {
    UnixMs wall_ms = 0;                   ///< the wall clock now
    ClockSync sync = ClockSync::Unknown;  ///< adjtimex's STA_UNSYNC, or Unknown
    std::string sync_error;               ///< why Unknown ("adjtimex: Operation not permitted")
};

struct ClockSettings {
    UnixMs earliest_ms = 0;  ///< [clock] earliest at 00:00 UTC
    ClockPolicy policy = ClockPolicy::Hold;
    bool require_sync = false;
};

/// Status `clock`: whether file names and timestamps can be believed, and why not.
struct ClockTrust {
    bool trusted = true;
    std::string reason;          ///< empty while trusted
    std::optional<bool> synced;  ///< the kernel's sync flag; nullopt: unknown
    ClockPolicy policy = ClockPolicy::Hold;
    UnixMs earliest_ms = 0;
    bool operator==(const ClockTrust&) const = default;
};

ClockSettings clock_settings(const Config& c);

/// Judges one reading.
ClockTrust judge_clock(const ClockSettings& s, const ClockReading& r);

/// The capture hold this trust asks for ("clock: ..."), empty when none: only
/// under [clock] unsynced = hold and while untrusted.
std::string clock_hold_reason(const ClockTrust& t);

}  // namespace fg
