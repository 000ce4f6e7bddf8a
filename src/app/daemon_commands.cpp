// Daemon::execute: the one place operator commands take effect, whether
// they come from MQTT or the console. Runs on the control thread.

#include <spdlog/spdlog.h>

#include <cmath>
#include <type_traits>

#include "app/daemon.hpp"
#include "core/sweep_plan_config.hpp"
#include "core/sweep_plan_travel.hpp"

namespace fg {

namespace {

CommandResult check_heading(double h) {
    if (!std::isfinite(h) || h < 0.0 || h >= 360.0) {
        return CommandResult::failure("heading " + std::to_string(h) +
                                      ": allowed a number of degrees in [0, 360)");
    }
    return CommandResult::success();
}

}  // namespace

CommandResult Daemon::execute(const OperatorCommand& command, const std::string& source) {
    if (shutting_down_) return CommandResult::failure("the daemon is shutting down");
    CommandResult r = std::visit([this](const auto& c) { return run_command(c); }, command);
    if (r.ok) {
        spdlog::info("{}: {} done", source, command_name(command));
        publish_status();
    } else {
        spdlog::warn("{}: {} refused: {}", source, command_name(command), r.error);
    }
    return r;
}

CommandResult Daemon::run_command(const op::Point& c) {
    if (auto r = check_heading(c.heading_deg); !r.ok) return r;
    if (auto why = unreachable_reason(c.heading_deg, travel_settings(opt_.config))) {
        return CommandResult::failure(*why);
    }
    control_code_ = 1;
    target_heading_ = c.heading_deg;
    operator_paused_ = false;
    resumed_sweep_ = false;
    apply_control();
    return CommandResult::success();
}

CommandResult Daemon::run_command(const op::Sweep&) {
    control_code_ = 0;
    operator_paused_ = false;
    resumed_sweep_ = false;
    apply_control();
    return CommandResult::success();
}

CommandResult Daemon::run_command(const op::Pause&) {
    operator_paused_ = true;
    apply_control();
    return CommandResult::success();
}

CommandResult Daemon::run_command(const op::Capture&) {
    if (paused_for_homing_) return CommandResult::failure("homing in progress: capture after it");
    capture_->capture_now();
    return CommandResult::success();
}

CommandResult Daemon::run_command(const op::Init&) {
    if (paused_for_homing_) return CommandResult::failure("homing is already running");
    if (auto error = run_homing()) return CommandResult::failure("homing failed: " + *error);
    return CommandResult::success();
}

CommandResult Daemon::run_command(const op::Raw& c) {
    try {
        const std::string line = encode_command(cmd::Raw{c.line});
        spdlog::info("raw command to the motor controller: '{}'", line);
        if (auto error = serial_->send(line)) return CommandResult::failure(*error);
    } catch (const std::invalid_argument& e) {
        return CommandResult::failure(e.what());
    }
    return CommandResult::success();
}

// No capture while the endstops are being found: the capture driver holds the
// cycle (mode and sweep plan kept) and releases it when homing ends.
std::optional<std::string> Daemon::run_homing() {
    if (homing_->active()) return std::nullopt;
    paused_for_homing_ = true;
    capture_->set_homing_hold(true);
    auto error = homing_->start([this](const std::string& failure) {
        paused_for_homing_ = false;
        capture_->set_homing_hold(false);
        if (!failure.empty()) record_error("homing: " + failure);
        publish_status();
    });
    publish_status();
    return error;
}

}  // namespace fg
