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
    std::optional<double> temp_c;

    bool operator==(const SimFaults&) const = default;
};

/// Longer than the daemon's 512-byte line limit (core/line_splitter.hpp).
inline constexpr std::size_t kGarbledLineBytes = 600;

/// What `garble on` sends instead of a telemetry line: kGarbledLineBytes bytes of
/// noise (no '\n' among them), then "\r\n". `seed` varies the noise.
std::string garbled_line(std::uint64_t seed);

/// Applies one control line to `faults`; returns the error (naming the line and what is
/// allowed) and leaves `faults` unchanged when the line is not understood.
std::optional<std::string> apply_fault_line(std::string_view line, SimFaults& faults);

}  // namespace fg
