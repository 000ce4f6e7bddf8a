#pragma once
// Faults the simulated motor controller can be told to show, for tests and demos.
//
// Control lines (firegimbal-sim --control FIFO; SimController::control()):
// | line               | effect                                                         |
// |--------------------|----------------------------------------------------------------|
// | stall on|off       | the axis stops where it is (a move resumes on `off`);          |
// |                    |   sgt_stat = 1, sgt_val drops to 0, is_moving says moving while |
// |                    |   a move is pending                                            |
// | deviation on|off   | deviation_warn = 1                                             |
// | xerr N             | N counts added to Xerr (0 = off), integer                      |
// | silence on|off     | no telemetry lines at all (staleness)                          |
// | garble on|off      | each telemetry line is replaced by kGarbledLineBytes bytes of  |
// |                    |   noise before its terminator (as a wrong baud rate reads)     |
// | temp C|off         | the temperature reads C degrees (off: the normal drift)        |
// | unplug on|off      | the serial device is removed (pty closed, its /dev/pts node and |
// |                    |   the link gone) and, on `off`, re-created at the same link    |
// |                    |   (SimController acts on it; needs a link path)                |
// | flood on|off       | telemetry at kFloodLinesPerSecond instead of telemetry_hz      |
// |                    |   (SimController acts on it)                                   |
// | clear              | all of the above off                                           |
//
// Pure parsing; no state beyond the struct.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fg {

struct SimFaults {
    bool stall = false;
    bool deviation = false;
    std::int64_t xerr_offset = 0;
    bool silent = false;
    bool garbled = false;
    bool unplugged = false;  ///< not the motor's: SimController removes the device
    bool flood = false;      ///< not the motor's: SimController's line rate
    std::optional<double> temp_c;

    bool operator==(const SimFaults&) const = default;
};

/// `flood on`: 50 times the default 20 lines/s, far faster than the daemon's loop needs.
inline constexpr double kFloodLinesPerSecond = 1000.0;

/// Longer than the daemon's 512-byte line limit (core/line_splitter.hpp).
inline constexpr std::size_t kGarbledLineBytes = 600;

/// What `garble on` sends instead of a telemetry line: kGarbledLineBytes bytes of
/// noise (no '\n' among them), then "\r\n". `seed` varies the noise.
std::string garbled_line(std::uint64_t seed);

/// Applies one control line to `faults`; returns the error (naming the line and what is
/// allowed) and leaves `faults` unchanged when the line is not understood.
std::optional<std::string> apply_fault_line(std::string_view line, SimFaults& faults);

}  // namespace fg
