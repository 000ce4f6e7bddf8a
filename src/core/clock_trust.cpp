#include "core/clock_trust.hpp"

#include "core/civil_date.hpp"
#include "core/config_keys_live.hpp"

namespace fg {

ClockSettings clock_settings(const Config& c) {
    return ClockSettings{effective_earliest_day(c) * kMsPerDay, c.clock.unsynced,
                         c.clock.require_sync};
}

ClockTrust judge_clock(const ClockSettings& s, const ClockReading& r) {
    ClockTrust t;
    t.policy = s.policy;
    t.earliest_ms = s.earliest_ms;
    if (r.sync != ClockSync::Unknown) t.synced = r.sync == ClockSync::Synced;
    if (r.wall_ms < s.earliest_ms) {
        t.trusted = false;
        const std::int64_t day =
            (r.wall_ms >= 0 ? r.wall_ms : r.wall_ms - kMsPerDay + 1) / kMsPerDay;
        t.reason = "wall clock reads " + format_iso_date(day) + ", before [clock] earliest " +
                   format_iso_date(s.earliest_ms / kMsPerDay);
        return t;
    }
    if (!s.require_sync) return t;
    if (r.sync == ClockSync::Unsynced) {
        t.trusted = false;
        t.reason =
            "the kernel reports the clock unsynchronised (adjtimex STA_UNSYNC) and "
            "[clock] require_sync = true";
    } else if (r.sync == ClockSync::Unknown) {
        t.trusted = false;
        t.reason = "the clock's sync state cannot be read (" + r.sync_error +
                   ") and [clock] require_sync = true";
    }
    return t;
}

std::string clock_hold_reason(const ClockTrust& t) {
    if (t.trusted || t.policy != ClockPolicy::Hold) return {};
    return "clock: " + t.reason;
}

}  // namespace fg
