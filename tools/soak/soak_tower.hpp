#pragma once
// fg-soak: the daemon under soak (`firegimbal --sim`) and what is measured of each of its
// lifetimes: RSS and open descriptors from /proc every second, and the counters of the
// last Status it published.
//
// Threads: the driver's thread only.

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/process.hpp"
#include "tools/soak/flat_fit.hpp"
#include "tools/soak/soak_report.hpp"

namespace fg::soak {

/// The rules a lifetime is judged by (docs/reliability.md, "Soak"): RSS in MiB on its
/// samples, descriptors on their 5-s floor and ceiling (flat_fit.hpp). The report words
/// them with flat_rule_texts().
inline constexpr FlatRule kRssRule{15.0, 15, 4.0, 3.0};
inline constexpr FlatRule kFdRule{15.0, 15, 3.0, 3.0, 5.0};

class SoakTower {
  public:
    /// The INI goes to dir/firegimbal.ini, the daemon's output to dir/firegimbal.log.
    SoakTower(std::filesystem::path dir, std::string ini);

    /// Starts a new lifetime at soak time t_s.
    void start(double t_s);
    bool running();
    /// Sends `sig` and waits up to `timeout` for the exit; ends the lifetime as `why`.
    /// Returns the exit code (128 + signal when killed), nullopt when it did not exit.
    std::optional<int> stop(int sig, std::chrono::milliseconds timeout, double t_s,
                            const std::string& why);
    /// One RSS and descriptor sample of the running daemon at soak time t_s. Not while
    /// `baseline_moved`: a GigE camera fault holds, and the daemon's memory and descriptors
    /// legitimately drop with the camera (Aravis frees its stream buffers, about 35 MiB,
    /// and 4 descriptors) and come back with it, a step a straight line would read as a
    /// leak or its absence.
    void sample(double t_s, bool baseline_moved = false);
    /// A live Status of the current lifetime.
    void on_status(const nlohmann::json& status);
    /// The lifetimes so far, each judged by kRssRule and kFdRule.
    std::vector<Lifetime> lifetimes() const;
    std::filesystem::path log_path() const { return dir_ / "firegimbal.log"; }
    std::filesystem::path config_path() const { return dir_ / "firegimbal.ini"; }

  private:
    struct Life {
        Lifetime summary;
        std::vector<Sample> rss_mib, fds;
        // What the descriptors were at the first judged sample and at the most judged, so a
        // rise can be named (descriptor_census.hpp).
        std::vector<std::string> fds_at_judging, fds_at_most;
        double fds_most_at_s = 0.0;
    };
    std::filesystem::path dir_;
    std::string ini_;
    fg::test::Process process_;
    std::vector<Life> lives_;
    bool live_ = false;
};

/// A "<field> <n> kB" line of a /proc status file (`field` with its colon, "VmHWM:") in
/// MiB; nullopt when the file or the line cannot be read.
std::optional<double> proc_status_mib(const std::string& status_path, std::string_view field);
/// VmRSS of `pid` in MiB from /proc; nullopt when it cannot be read.
std::optional<double> rss_mib(int pid);
/// The link targets of /proc/<pid>/fd by descriptor_kind (one per open descriptor);
/// nullopt when it cannot be read.
std::optional<std::vector<std::string>> open_fds(int pid);

}  // namespace fg::soak
