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
// | temp C|off         | the temperature reads C degrees (off: the normal drift)        |
// | clear              | all of the above off                                           |
//
// Pure parsing; no state beyond the struct.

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
    std::optional<double> temp_c;

    bool operator==(const SimFaults&) const = default;
};

/// Applies one control line to `faults`; returns the error (naming the line and what is
/// allowed) and leaves `faults` unchanged when the line is not understood.
std::optional<std::string> apply_fault_line(std::string_view line, SimFaults& faults);

}  // namespace fg
