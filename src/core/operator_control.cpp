#include "core/operator_control.hpp"

#include <cmath>

#include "core/control_message.hpp"
#include "core/sweep_plan_config.hpp"

namespace fg {

namespace {

std::optional<std::string> heading_problem(double h) {
    if (!std::isfinite(h) || h < 0.0 || h >= 360.0) {
        return "heading " + std::to_string(h) + ": allowed a number of degrees in [0, 360)";
    }
    return std::nullopt;
}

}  // namespace

OperatorSettings operator_settings(const Config& c) {
    return OperatorSettings{c.capture.control_code, c.capture.target_heading, travel_settings(c)};
}

OperatorControl::OperatorControl(OperatorSettings settings)
    : s_(std::move(settings)), code_(s_.control_code), target_(s_.target_heading) {}

bool OperatorControl::redelivered(const std::string& topic, std::string_view payload,
                                  bool retained) {
    const auto seen = last_payload_.find(topic);
    const bool same = seen != last_payload_.end() && seen->second == payload;
    last_payload_[topic] = std::string(payload);
    return retained && same;
}

ControlAction OperatorControl::on_control_code(std::string_view payload, bool retained) {
    if (redelivered("ControlCode", payload, retained)) return control::Nothing{};
    const auto parsed = parse_control_code(payload);
    if (const auto* err = std::get_if<ControlError>(&parsed)) return control::Refused{err->message};
    const int code = std::get<int>(parsed);
    // A retained order first seen now (a reconnect after a change made while away)
    // that is already in force starts nothing; a fresh one always acts.
    if (retained && code == code_) return control::Nothing{};
    code_ = code;
    paused_ = false;
    resumed_sweep_ = false;
    return set_mode();
}

ControlAction OperatorControl::on_target_heading(std::string_view payload, bool retained) {
    if (redelivered("TargetHDG", payload, retained)) return control::Nothing{};
    const auto parsed = parse_target_heading(payload);
    if (const auto* err = std::get_if<ControlError>(&parsed)) return control::Refused{err->message};
    const double heading = std::get<double>(parsed);
    if (retained && target_ == heading) return control::Nothing{};
    if (auto why = unreachable_reason(heading, s_.travel)) {
        return control::Refused{"TargetHDG '" + escape_payload(payload) + "' refused: " + *why};
    }
    target_ = heading;
    resumed_sweep_ = false;
    return set_mode();
}

ControlAction OperatorControl::point(double heading_deg) {
    if (auto why = heading_problem(heading_deg)) return control::Refused{*why};
    if (auto why = unreachable_reason(heading_deg, s_.travel)) return control::Refused{*why};
    code_ = 1;
    target_ = heading_deg;
    paused_ = false;
    resumed_sweep_ = false;
    return set_mode();
}

ControlAction OperatorControl::sweep() {
    code_ = 0;
    paused_ = false;
    resumed_sweep_ = false;
    return set_mode();
}

ControlAction OperatorControl::pause() {
    paused_ = true;
    return set_mode();
}

ControlAction OperatorControl::capture() const {
    if (homing_) return control::Refused{"homing in progress: capture after it"};
    return control::CaptureNow{};
}

ControlAction OperatorControl::init() const {
    if (homing_) return control::Refused{"homing is already running"};
    return control::StartHoming{};
}

void OperatorControl::resume_due() {
    resumed_sweep_ = true;
}

ControlMode OperatorControl::mode() const {
    if (paused_) return ControlMode::Pause;
    return code_ == 1 && !resumed_sweep_ ? ControlMode::Point : ControlMode::Sweep;
}

const char* OperatorControl::status_mode(ControlMode cycle_mode) const {
    return homing_ ? "pause" : to_string(cycle_mode);
}

}  // namespace fg
