#pragma once
// What an operator can ask of the tower, whichever way it arrives (the MQTT
// Command topic, the console, the plain ControlCode/TargetHDG topics). Every
// source turns its input into one of these and hands it to the daemon's one
// execute(), so the behaviour and the error texts are the same everywhere.

#include <string>
#include <variant>

namespace fg {

namespace op {
struct Point {
    double heading_deg;  ///< [0, 360)
};
struct Sweep {};
struct Pause {};
struct Capture {};  ///< one capture cycle now, whatever the mode
struct Init {};     ///< the endstop-finding sequence
struct Raw {
    std::string line;  ///< sent to the motor controller verbatim (logged)
};
}  // namespace op

using OperatorCommand =
    std::variant<op::Point, op::Sweep, op::Pause, op::Capture, op::Init, op::Raw>;

struct CommandResult {
    bool ok = true;
    std::string error;  ///< when !ok: what was wrong and what is allowed

    static CommandResult success() { return {}; }
    static CommandResult failure(std::string why) { return {false, std::move(why)}; }
};

/// "point", "sweep", ...: for logs and acknowledgements.
const char* command_name(const OperatorCommand& c);

}  // namespace fg
