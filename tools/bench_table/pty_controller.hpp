#pragma once
// fg-bench-table: the harness itself as the motor controller, over a pty (sim/pty), so the
// reaction latency is measured from the moment the telemetry line that completes the
// stationary rule is written to the pty, as issue 12 defines it, and the idle CPU of the
// daemon does not include a simulator's.
//
// It streams a telemetry line every `period` at a fixed heading. Every command line the
// daemon sends (`p`, `kd<h>`) starts a "moving" stretch of `moving_for` (is_moving = 0),
// then the lines say stationary again (is_moving = 1, the default polarity). With
// moving_for longer than [motion] stop_delay_ms and at least stable_samples lines in it,
// the first stationary line after a command is the one that completes the rule; with
// [motion] reuse_rest a cycle that sends no command triggers on the first stationary line
// after the previous kept trigger. So the write time (Unix us) of every stationary line is
// recorded, and each trigger is matched to the latest one before it.
//
// Threads: one thread of its own; stationary_writes() from any thread.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/pty.hpp"

namespace fg::bench {

class PtyController {
  public:
    PtyController(double heading_deg, std::chrono::milliseconds period,
                  std::chrono::milliseconds moving_for);
    ~PtyController();
    PtyController(const PtyController&) = delete;
    PtyController& operator=(const PtyController&) = delete;

    /// What the daemon opens as [serial] device.
    const std::string& device() const { return pty_.slave_path(); }
    /// Unix us of each stationary line, oldest first.
    std::vector<std::int64_t> stationary_writes() const;
    std::uint64_t commands() const;

  private:
    void run(std::stop_token stop);  // Threads: the controller thread
    void read_commands(std::chrono::steady_clock::time_point now);

    Pty pty_;
    double heading_;
    std::chrono::milliseconds period_;
    std::chrono::milliseconds moving_for_;
    std::chrono::steady_clock::time_point moving_until_{};
    std::string partial_;
    mutable std::mutex mutex_;
    std::vector<std::int64_t> writes_;
    std::uint64_t commands_ = 0;
    std::jthread thread_;
};

/// The latency of each trigger (Unix us) after the latest stationary line written at
/// or before it, in ms; triggers with no such line are skipped.
std::vector<double> reaction_latencies_ms(const std::vector<std::int64_t>& line_writes_us,
                                          const std::vector<std::int64_t>& triggers_us);

}  // namespace fg::bench
