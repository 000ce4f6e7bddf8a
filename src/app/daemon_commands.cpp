// Daemon: operator input (Daemon::execute for MQTT Commands and the console, the
// plain ControlCode/TargetHDG topics) handed to the core policy (OperatorControl),
// and what it decides carried out. Runs on the control thread.

#include <spdlog/spdlog.h>

#include <algorithm>
#include <type_traits>

#include "app/daemon.hpp"
#include "core/control_message.hpp"

namespace fg {

CommandResult Daemon::execute(const OperatorCommand& command, const std::string& source) {
    if (shutting_down_) return CommandResult::failure("the daemon is shutting down");
    CommandResult r = std::visit([this](const auto& c) { return run_command(c); }, command);
    if (r.ok) {
        spdlog::info("{}: {} done", source, command_name(command));
        if (!only_reads(command)) publish_status();  // a listing changes nothing
    } else {
        spdlog::warn("{}: {} refused: {}", source, command_name(command), r.error);
    }
    return r;
}

void Daemon::on_control(const std::string& leaf, const std::string& payload, bool retained) {
    if (leaf == "Command") return commands_->on_message(payload, retained);
    ControlAction action;
    if (leaf == "ControlCode") {
        action = control_->on_control_code(payload, retained);
    } else if (leaf == "TargetHDG") {
        action = control_->on_target_heading(payload, retained);
    } else {
        return;
    }
    if (const auto* refused = std::get_if<control::Refused>(&action)) {
        return record_error(refused->error);
    }
    if (std::holds_alternative<control::Nothing>(action)) return;
    spdlog::info("control: {} = {}{}", leaf, escape_payload(payload),
                 retained ? " (retained)" : "");
    apply(action);
}

// During homing a mode is applied too: capture is held until the sequence ends.
CommandResult Daemon::apply(const ControlAction& action) {
    return std::visit(
        [this](const auto& a) {
            using T = std::decay_t<decltype(a)>;
            if constexpr (std::is_same_v<T, control::Refused>) {
                return CommandResult::failure(a.error);
            } else {
                if constexpr (std::is_same_v<T, control::SetMode>) {
                    capture_->set_mode(a.mode, a.target);
                    publish_status();
                } else if constexpr (std::is_same_v<T, control::CaptureNow>) {
                    capture_->capture_now();
                } else if constexpr (std::is_same_v<T, control::StartHoming>) {
                    if (auto error = run_homing())
                        return CommandResult::failure("homing failed: " + *error);
                }
                return CommandResult::success();
            }
        },
        action);
}

CommandResult Daemon::run_command(const op::Point& c) {
    return apply(control_->point(c.heading_deg));
}

CommandResult Daemon::run_command(const op::Sweep&) {
    return apply(control_->sweep());
}

CommandResult Daemon::run_command(const op::Pause&) {
    return apply(control_->pause());
}

CommandResult Daemon::run_command(const op::Capture&) {
    return apply(control_->capture());
}

CommandResult Daemon::run_command(const op::Init&) {
    return apply(control_->init());
}

CommandResult Daemon::run_command(const op::Raw& c) {
    try {
        const std::string line = encode_command(cmd::Raw{c.line});
        spdlog::info("raw command to the motor controller: '{}'", line);
        if (auto error = serial_->send(line)) return CommandResult::failure(*error);
        capture_->break_rest();  // the gimbal may move: the next cycle stops it again
    } catch (const std::invalid_argument& e) {
        return CommandResult::failure(e.what());
    }
    return CommandResult::success();
}

CommandResult Daemon::run_command(const op::Fetch& c) {
    return broker_->fetch(c);
}

// From the retention index: a short lock, no folder read on the control thread.
CommandResult Daemon::run_command(const op::Files& c) {
    CommandResult r;
    r.listing = retention_->list(c);
    return r;
}

// No capture while the endstops are being found: the capture driver holds the
// cycle (mode and sweep plan kept) and releases it when homing ends.
std::optional<std::string> Daemon::run_homing() {
    if (homing_->active()) return std::nullopt;
    control_->homing_started();
    capture_->set_homing_hold(true);
    auto error = homing_->start([this](const std::string& failure) {
        control_->homing_finished();
        capture_->set_homing_hold(false);
        if (!failure.empty()) record_error("homing: " + failure);
        publish_status();
    });
    publish_status();
    return error;
}

// The holds the daemon decides (Status capture_held): a full disk (until space is
// back, app/daemon_storage.cpp), an untrusted clock under [clock] unsynced = hold
// (its files would be misnamed), and no camera online (a cycle would move the
// gimbal and capture nothing).
void Daemon::update_camera_hold() {
    const bool any = std::any_of(cameras_online_.begin(), cameras_online_.end(),
                                 [](const auto& cam) { return cam.second; });
    if (read_only_) return capture_->set_daemon_hold("storage read-only");
    if (disk_full_) return capture_->set_daemon_hold("disk full");
    std::string reason = clock_hold_reason(live_.clock);
    if (reason.empty() && !any) reason = "no camera online";
    capture_->set_daemon_hold(std::move(reason));
}

}  // namespace fg
