#pragma once
// fg-soak: its command line. Pure: parse_soak_args throws std::invalid_argument naming
// the bad flag or value and what is allowed.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/soak/fault_schedule.hpp"

namespace fg::soak {

struct SoakOptions {
    std::chrono::seconds duration{300};
    std::optional<std::uint64_t> seed;  ///< nullopt: chosen at start and printed
    std::filesystem::path out = "build/soak";
    ScheduleSettings schedule;
    int cameras = 3;
    std::uint64_t tmpfs_mib = 64;  ///< the image root's size
    std::chrono::seconds recovery_timeout{60};
    bool help = false;
};

/// "90s", "5m", "2h", "300" (seconds): at least 1 s, at most 7 days.
std::chrono::seconds parse_duration(const std::string& text);
/// "3-8" (seconds, min-max) or "5" (both).
std::pair<Millis, Millis> parse_seconds_range(const std::string& flag, const std::string& text);
/// camera_killed, camera_lossy or camera_absent_start is among the faults: the tower gets
/// the fake GigE camera too.
bool wants_gige(const SoakOptions& o);
SoakOptions parse_soak_args(const std::vector<std::string>& args);
std::string soak_usage();

}  // namespace fg::soak
