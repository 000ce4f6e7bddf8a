#pragma once
// The two timings of a capture cycle that `make bench` reports (docs/performance.md, The
// bench table), measured on the control loop and written as one debug log line per cycle:
//
//   cycle 17 timing: reaction 0.041 ms, trigger at 1765572000123456 us, overhead 3.412 ms
//       (stationary to kept frames enqueued 3.412 ms, settle waits 0 ms)
//
// - reaction: from the start of the handler that found the gimbal stationary (the telemetry
//   line that completed the rule, or the stop-delay timer) to the first trigger issued.
// - trigger at: that trigger's wall clock in Unix microseconds, so a harness that wrote the
//   completing line to the pty can measure line written -> trigger issued.
// - overhead: stationary to every kept frame enqueued (the cycle's end), minus the configured
//   settle waits (settle_frames x trigger_spacing_ms).
//
// Pure: the caller passes every time in. Threads: one owner (the control thread).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/time.hpp"

namespace fg {

/// One cycle's timing, as written to and read back from the log line.
struct CycleTimingRecord {
    std::uint64_t cycle = 0;
    double reaction_ms = 0.0;
    std::int64_t trigger_unix_us = 0;
    double overhead_ms = 0.0;
    double enqueued_ms = 0.0;  ///< stationary to kept frames enqueued, settle waits included
    double settle_waits_ms = 0.0;
};

class CycleTiming {
  public:
    /// The cycle's first trigger was issued at `issued` (wall clock `unix_us`); `stationary`
    /// is when the handler that found the gimbal stationary began.
    void on_first_trigger(std::uint64_t cycle, TimePoint stationary, TimePoint issued,
                          std::int64_t unix_us);
    /// The cycle ended (every kept frame enqueued or given up) at `now`. Returns its record
    /// when its first trigger was seen, else nullopt (an aborted or untimed cycle).
    std::optional<CycleTimingRecord> on_finished(std::uint64_t cycle, TimePoint now,
                                                 Millis settle_waits);

  private:
    std::optional<CycleTimingRecord> open_;
    TimePoint stationary_{};
};

/// The log line's text (after the logger's own prefix).
std::string format_cycle_timing(const CycleTimingRecord& r);
/// Finds a cycle timing line's text inside `line` (a whole log line); nullopt when there is
/// none or it does not parse.
std::optional<CycleTimingRecord> parse_cycle_timing(std::string_view line);

}  // namespace fg
