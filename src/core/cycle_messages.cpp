#include "core/cycle_messages.hpp"

#include "core/heading_spread.hpp"

namespace fg {

std::string describe_mode(ControlMode mode, const std::optional<double>& target) {
    std::string s = to_string(mode);
    if (mode == ControlMode::Point && target) s += " " + format_deg(*target) + " deg";
    return s;
}

std::string stop_timeout_reason(Millis timeout, bool no_samples,
                                const std::optional<MotorTelemetry>& last,
                                const std::optional<double>& commanded) {
    std::string r = "stop timeout: gimbal not stationary ";
    if (commanded) r += "at the commanded " + format_deg(*commanded) + " deg ";
    r += std::to_string(timeout.count()) + " ms after the stop request";
    if (no_samples || !last) {
        r += " (no telemetry since the stop request";
        if (last) r += "; last heading " + format_deg(last->hdg) + " deg";
        return r + ")";
    }
    return r + " (last heading " + format_deg(last->hdg) +
           " deg, is_moving=" + std::to_string(last->is_moving) + ")";
}

}  // namespace fg
