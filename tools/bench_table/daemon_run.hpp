#pragma once
// fg-bench-table: the real daemon (`build/bin/firegimbal`) against a private mosquitto on a
// free 127.0.0.1 port (tests/support), as a ground station sees it.
//
// ThroughputSession: `--sim`, the four tower cameras, interval 0, no settle frames, triggers
// not spaced (trigger_spacing_ms 0), the gimbal pointed and held still: start-up (spawn -> first
// CamEvent), frames saved per second and dropped (Status counters over the measured window), RSS
// every second, the queued frames, each cycle's overhead and the cycles' spacing (the daemon's
// "cycle N timing" debug line, core/cycle_timing), and the daemon's CPU by thread over the windows.
//
// run_reaction: no `--sim` motor: the harness is the motor controller (pty_controller), the
// cameras `backend = sim`; reaction latency (line written -> trigger issued), then the paused
// daemon's CPU with telemetry still streaming.
//
// Threads: the caller's (plus the probe's Paho threads and the controller's own).

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tools/soak/flat_fit.hpp"

namespace fg::bench {

struct RunLengths {
    int rounds = 3;            ///< throughput windows, the pool measured before and after each
    double warmup_s = 5.0;     ///< throughput: after a (re)start, before each window
    double measure_s = 20.0;   ///< each throughput window
    double reaction_s = 30.0;  ///< reaction: cycles timed
    double idle_s = 30.0;      ///< paused daemon's CPU
};

struct ThroughputResult {
    double startup_s = 0.0;          ///< spawn -> first CamEvent received
    double frames_per_s = 0.0;       ///< every window together
    std::vector<double> window_fps;  ///< each window's
    std::uint64_t saved = 0;         ///< in the windows
    std::uint64_t dropped = 0;
    std::uint64_t dropped_total = 0;      ///< since start, warm-up included
    std::uint64_t backlog_waits = 0;      ///< in the window
    double seconds = 0.0;                 ///< the window, by the daemon's uptime_s
    std::vector<double> overhead_ms;      ///< cycles triggered in the window
    std::vector<soak::Sample> rss_mib;    ///< t = seconds since spawn
    double queued_mib_max = 0.0;          ///< largest sum of queued frames' bytes seen in Status
    std::vector<double> cycle_period_ms;  ///< trigger to the next cycle's trigger, in the windows
    double cpu_s = 0.0;                   ///< the daemon's utime + stime over the windows
    std::map<std::string, double> thread_cpu_s;  ///< the same by thread name
};

struct Tower;

/// The throughput run as windows between which the daemon is paused (the in-process pool
/// then runs alone), so its frames/s and the pool's are measured in turns on the same load.
class ThroughputSession {
  public:
    /// Starts the broker and the daemon; returns once the first CamEvent arrived (start-up).
    /// `telemetry_hz`: the simulated controller's lines a second ([sim] telemetry_hz).
    ThroughputSession(std::uint32_t width, std::uint32_t height, int telemetry_hz,
                      const std::filesystem::path& dir);
    ~ThroughputSession();
    ThroughputSession(const ThroughputSession&) = delete;
    ThroughputSession& operator=(const ThroughputSession&) = delete;

    /// Resumes a paused daemon (Command point), waits warmup_s, measures measure_s.
    void window(double warmup_s, double measure_s);
    /// Command pause; returns once no file has appeared or gone for 2 s.
    void pause();
    /// Stops the daemon (SIGTERM, expects exit 0); what the windows measured.
    ThroughputResult finish();

  private:
    std::unique_ptr<Tower> tower_;
    std::uint32_t width_;
    std::uint32_t height_;
    bool paused_ = false;
    ThroughputResult r_;
    std::vector<std::pair<std::int64_t, std::int64_t>> windows_;  ///< Unix us, from and to
};

struct ReactionResult {
    std::vector<double> reaction_ms;   ///< line written -> trigger issued
    std::vector<double> in_daemon_ms;  ///< the daemon's own "reaction" (handler -> trigger)
    double idle_cpu_percent = 0.0;     ///< of one core, paused
    double idle_seconds = 0.0;
};

ReactionResult run_reaction(const RunLengths& len, std::uint32_t width, std::uint32_t height,
                            const std::filesystem::path& dir);

}  // namespace fg::bench
