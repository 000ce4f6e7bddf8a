// Daemon: the sweep plan, homing and motor-health parts of Status, and the
// hooks the capture driver calls for them. Runs on the control thread.

#include <spdlog/spdlog.h>

#include <chrono>

#include "app/daemon.hpp"

namespace fg {

namespace {

// A steady-clock instant as Unix milliseconds, for Status.
UnixMs to_unix_ms(TimePoint t) {
    using namespace std::chrono;
    const auto wall = system_clock::now() + duration_cast<system_clock::duration>(t - Clock::now());
    return duration_cast<milliseconds>(wall.time_since_epoch()).count();
}

std::optional<UnixMs> to_unix_ms(const std::optional<TimePoint>& t) {
    if (!t) return std::nullopt;
    return to_unix_ms(*t);
}

}  // namespace

// Capture driver hook: resume_after expired; the pointed mode is over until the
// next point / ControlCode / TargetHDG (core/operator_control.hpp).
void Daemon::on_resumed_sweep() {
    control_->resume_due();
    publish_status();
}

// Capture driver hook: a fault or warning changed (it has logged it already).
void Daemon::on_health(const HealthEvent& e) {
    if (e.kind == HealthEvent::Kind::FaultRaised) last_error_ = e.message;
    publish_status();
}

MotionStatus Daemon::motion_status() const {
    MotionStatus m;
    const CaptureCycle& cycle = capture_->cycle();
    const SweepPlan& plan = cycle.plan();
    m.plan = plan.kind() == SweepKind::Headings ? "headings" : "firmware";
    m.stop_index = plan.index();
    m.stops = plan.size();
    m.capture = plan.capture();
    m.captures = plan.captures();
    m.heading = plan.heading();
    m.resume_at = cycle.mode() == ControlMode::Point ? to_unix_ms(cycle.resume_at()) : std::nullopt;
    m.capture_held = capture_->hold_reason();
    const HomingProgress& h = homing_->progress();
    m.homing = h.active;
    m.homing_step = h.step;
    m.homing_step_index = h.step_index;
    m.homing_steps = h.steps;
    m.homing_wait_until = to_unix_ms(h.wait_until);
    m.homing_result = h.result;
    const MotorHealth& health = capture_->health();
    m.position_trusted = health.position_trusted();
    for (Fault f : health.faults())
        m.faults.emplace_back(to_string(f));
    for (Warning w : health.warnings())
        m.warnings.emplace_back(to_string(w));
    m.last_fault = health.last_fault();
    return m;
}

}  // namespace fg
