#pragma once
// Commands to the motor controller (DESIGN.md 2.3), one line each.

#include <chrono>
#include <string>
#include <variant>
#include <vector>

namespace fg {

namespace cmd {
struct Stop {};  ///< `p`: stop / advance to the next sweep position
struct DriveTo {
    double heading_deg;  ///< `kd<heading>`
};
struct Raw {
    std::string line;  ///< endstop steps (`r`, `e`, `q`, `y`, `ud56`) and console `raw`
};
}  // namespace cmd

using MotorCommand = std::variant<cmd::Stop, cmd::DriveTo, cmd::Raw>;

/// The line to send, without the newline: "p", "kd123.4", ...
/// kd headings are normalised to [0, 360) and printed with at most 2 decimals, no trailing
/// zeros ("kd0", "kd359.99"). Throws std::invalid_argument for a non-finite heading and for a
/// Raw line that is empty or holds CR, LF or any byte outside printable ASCII.
std::string encode_command(const MotorCommand& c);

/// The endstop-finding sequence; the 60 s wait goes between `q` and `y`.
struct HomingStep {
    std::string line;
    bool wait_after = false;  ///< wait the homing delay after sending this line
};
/// r, e, q (wait_after), y, ud56.
std::vector<HomingStep> homing_sequence();

/// The wait after the step marked wait_after (DESIGN.md 2.3).
inline constexpr std::chrono::seconds kHomingWait{60};

}  // namespace fg
