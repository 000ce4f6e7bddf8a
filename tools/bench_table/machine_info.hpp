#pragma once
// fg-bench-table: what the table says about the machine it ran on, from /proc and git.
// Threads: the caller's thread only.

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace fg::bench {

/// /proc/loadavg's 1, 5 and 15 minute averages (zeros when unreadable).
std::array<double, 3> load_average();
/// The first "model name" of /proc/cpuinfo, or "unknown".
std::string cpu_model();
/// `git describe --always --dirty` of the source tree, or "unknown".
std::string git_revision(const std::filesystem::path& source_dir);
/// Now, UTC, ISO 8601 to the second.
std::string utc_now();
/// utime + stime of `pid` in seconds (/proc/<pid>/stat); nullopt when unreadable.
std::optional<double> cpu_seconds(int pid);
/// utime + stime of each thread of `pid` in seconds, summed by thread name
/// (/proc/<pid>/task/*/comm and stat); empty when unreadable.
std::map<std::string, double> thread_cpu_seconds(int pid);
/// VmHWM (the peak RSS) of this process in MiB.
std::optional<double> own_peak_rss_mib();
/// Clears this process's VmHWM to its current RSS (/proc/self/clear_refs 5).
bool reset_own_peak_rss();

}  // namespace fg::bench
