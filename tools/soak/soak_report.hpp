#pragma once
// fg-soak: the soak's result and its two renderings, Markdown (printed, and pasted into
// docs/reliability.md) and JSON (for tools). Pure: everything is filled in by the driver.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/soak/flat_fit.hpp"
#include "tools/soak/reconcile.hpp"
#include "tools/soak/recovery.hpp"

namespace fg::soak {

/// One run of the daemon between two starts (a SIGKILL or SIGTERM fault ends one).
struct Lifetime {
    double start_s = 0.0;
    double end_s = 0.0;
    std::size_t samples = 0;
    double rss_first_mib = 0.0, rss_last_mib = 0.0;
    int fds_first = 0, fds_last = 0;
    int fds_most = 0;  ///< the most descriptors of one sample, at fds_most_at_s
    double fds_most_at_s = 0.0;
    std::string fds_beyond_judging;  ///< what that sample had beyond the first judged one
    FlatVerdict rss;                 ///< in MiB
    FlatVerdict fds;
    std::uint64_t cycles = 0;  ///< the last Status's cycles_completed
    std::uint64_t frames_saved = 0;
    std::uint64_t frames_failed = 0;
    std::uint64_t events_dropped = 0;
    std::uint64_t journal_records_skipped = 0;
    std::string end;  ///< "daemon_kill", "daemon_term (exit 0)", "end of soak (exit 0)"
};

struct SoakReport {
    std::uint64_t seed = 0;
    double planned_s = 0.0;
    double actual_s = 0.0;
    std::vector<std::string> cameras;
    std::map<std::string, std::size_t> files_by_camera;  ///< saved files, by their camera
    std::string rss_rule, fd_rule, recovery_rule;
    Reconciliation reconciliation;
    std::vector<FaultRecord> faults;
    std::vector<std::string> not_injected;  ///< enabled kinds the soak ended before
    std::vector<Lifetime> lifetimes;
    std::optional<double> loop_lag_max_ms;  ///< Status `loop.lag_max_ms`, largest seen
    std::vector<std::string> failures;      ///< empty: the soak passed

    bool passed() const { return failures.empty(); }
    std::uint64_t cycles() const;         ///< summed over the lifetimes
    std::uint64_t frames_failed() const;  ///< summed over the lifetimes
};

std::string to_markdown(const SoakReport& r);
nlohmann::ordered_json to_json(const SoakReport& r);

}  // namespace fg::soak
