#pragma once
// Commands to the motor controller (DESIGN.md 2.3), one line each.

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
std::string encode_command(const MotorCommand& c);

/// The endstop-finding sequence; the 60 s wait goes between `q` and `y`.
struct HomingStep {
    std::string line;
    bool wait_after = false;  ///< wait the homing delay after sending this line
};
std::vector<HomingStep> homing_sequence();

}  // namespace fg
