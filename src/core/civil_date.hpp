#pragma once
// Calendar dates (proleptic Gregorian, UTC) as days since 1970-01-01, for
// [clock] earliest. Pure arithmetic (Howard Hinnant's days_from_civil), no
// time zone and no clock.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fg {

/// "2026-01-01" -> days since 1970-01-01; nullopt unless it is YYYY-MM-DD, a real
/// date, in years 1970..9999.
std::optional<std::int64_t> parse_iso_date(std::string_view text);

/// Days since 1970-01-01 -> "YYYY-MM-DD".
std::string format_iso_date(std::int64_t days);

inline constexpr std::int64_t kMsPerDay = 86'400'000;

}  // namespace fg
