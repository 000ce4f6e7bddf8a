// core/clock_trust and core/civil_date: when the wall clock may name files.

#include "core/clock_trust.hpp"

#include <gtest/gtest.h>

#include "core/civil_date.hpp"
#include "core/config_parser.hpp"

namespace fg {
namespace {

constexpr UnixMs kJan2026 = 20454LL * kMsPerDay;  // 2026-01-01T00:00Z

ClockSettings settings(bool require_sync = false, ClockPolicy p = ClockPolicy::Hold) {
    return ClockSettings{kJan2026, p, require_sync};
}

TEST(CivilDate, ParsesAndFormatsIsoDatesAsDaysSince1970) {
    EXPECT_EQ(parse_iso_date("1970-01-01"), 0);
    EXPECT_EQ(parse_iso_date("2026-01-01"), 20454);
    EXPECT_EQ(parse_iso_date("2024-02-29"), 19782);
    EXPECT_EQ(format_iso_date(20454), "2026-01-01");
    EXPECT_EQ(format_iso_date(19782), "2024-02-29");
}

TEST(CivilDate, RefusesWhatIsNotARealDate) {
    for (const char* bad : {"2025-02-29", "2026-13-01", "2026-00-10", "2026-1-1", "1969-12-31",
                            "2026/01/01", "", "2026-01-01T00:00"})
        EXPECT_FALSE(parse_iso_date(bad)) << bad;
}

TEST(ClockTrust, AClockIn1970IsNotTrustedAndHoldsCaptureSayingWhy) {
    const ClockTrust t = judge_clock(settings(), ClockReading{86'400'000, ClockSync::Synced, {}});
    EXPECT_FALSE(t.trusted);
    EXPECT_NE(t.reason.find("1970-01-02"), std::string::npos) << t.reason;
    EXPECT_NE(t.reason.find("2026-01-01"), std::string::npos) << t.reason;
    EXPECT_EQ(clock_hold_reason(t), "clock: " + t.reason);
}

TEST(ClockTrust, FlagPolicyCapturesWithoutAHold) {
    const ClockTrust t =
        judge_clock(settings(false, ClockPolicy::Flag), ClockReading{0, ClockSync::Synced, {}});
    EXPECT_FALSE(t.trusted);
    EXPECT_EQ(clock_hold_reason(t), "");
}

TEST(ClockTrust, FromTheEarliestDateOnTheClockIsTrusted) {
    EXPECT_TRUE(judge_clock(settings(), ClockReading{kJan2026, ClockSync::Synced, {}}).trusted);
    EXPECT_FALSE(
        judge_clock(settings(), ClockReading{kJan2026 - 1, ClockSync::Synced, {}}).trusted);
}

TEST(ClockTrust, AnUnsyncedKernelClockIsTrustedUnlessSyncIsRequired) {
    const ClockReading unsynced{kJan2026 + 5, ClockSync::Unsynced, {}};
    const ClockTrust lax = judge_clock(settings(false), unsynced);
    EXPECT_TRUE(lax.trusted);
    EXPECT_EQ(lax.synced, false);
    const ClockTrust strict = judge_clock(settings(true), unsynced);
    EXPECT_FALSE(strict.trusted);
    EXPECT_NE(strict.reason.find("STA_UNSYNC"), std::string::npos) << strict.reason;
}

TEST(ClockTrust, AnUnreadableSyncStateIsNotTrustedWhenSyncIsRequired) {
    const ClockReading r{kJan2026 + 5, ClockSync::Unknown, "adjtimex: Operation not permitted"};
    EXPECT_TRUE(judge_clock(settings(false), r).trusted);
    const ClockTrust t = judge_clock(settings(true), r);
    EXPECT_FALSE(t.trusted);
    EXPECT_FALSE(t.synced.has_value());
    EXPECT_NE(t.reason.find("Operation not permitted"), std::string::npos) << t.reason;
}

TEST(ClockConfig, EarliestDefaultsToTheBuildDateAndTakesADate) {
    const Config defaults = parse_config("", "t.ini", {});
    EXPECT_FALSE(defaults.clock.earliest_day.has_value());
    EXPECT_EQ(defaults.clock.unsynced, ClockPolicy::Hold);
    EXPECT_GT(clock_settings(defaults).earliest_ms, kJan2026 - 365 * kMsPerDay);
    const Config set =
        parse_config("[clock]\nearliest = 2030-06-01\nunsynced = flag\n", "t.ini", {});
    EXPECT_EQ(clock_settings(set).earliest_ms, *parse_iso_date("2030-06-01") * kMsPerDay);
    EXPECT_EQ(set.clock.unsynced, ClockPolicy::Flag);
}

TEST(ClockConfig, ABadEarliestDateIsAConfigErrorNamingWhatIsAllowed) {
    try {
        parse_config("[clock]\nearliest = 2026-02-30\n", "t.ini", {});
        FAIL() << "accepted";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("t.ini:2: [clock] earliest = '2026-02-30': must be a "
                                             "date YYYY-MM-DD"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace fg
