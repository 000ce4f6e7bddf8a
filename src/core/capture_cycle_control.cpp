// CaptureCycle: the control side (mode, target, hold, capture now, back-pressure, live
// reload): what the operator and the daemon change between and during cycles. The cycle
// itself is in capture_cycle.cpp. Pure; the control thread owns the object.

#include <algorithm>
#include <cassert>

#include "core/capture_cycle.hpp"
#include "core/cycle_messages.hpp"

namespace fg {

Actions CaptureCycle::set_mode(ControlMode mode, std::optional<double> target_deg, TimePoint now) {
    Actions out;
    advance(now, out);  // settle whatever was already due under the old mode
    change_mode(mode, target_deg, now, out);
    return out;
}

void CaptureCycle::change_mode(ControlMode mode, std::optional<double> target_deg, TimePoint now,
                               Actions& out) {
    assert(!target_deg || (*target_deg >= 0.0 && *target_deg < 360.0));
    const bool target_changed = target_deg && (!target_ || *target_deg != *target_);
    if (target_deg) target_ = *target_deg;
    const bool changed = mode != mode_ || (mode == ControlMode::Point && target_changed);
    mode_ = mode;
    if (!started_ || !changed) return;
    // An operator pointed the gimbal: back to the sweep after resume_after (if set).
    if (mode_ == ControlMode::Point && s_.resume_after.count() > 0) {
        resume_at_ = now + s_.resume_after;
    } else {
        resume_at_.reset();
    }

    const bool run = mode_ != ControlMode::Pause;
    switch (phase_) {
        case Phase::Waiting:
            next_start_ = run ? std::optional<TimePoint>(now) : std::nullopt;
            break;
        case Phase::Stopping:
            abort_cycle("interrupted before the gimbal stopped: control changed to " +
                            describe_mode(mode_, target_),
                        out);
            next_start_ = run ? std::optional<TimePoint>(now) : std::nullopt;
            run_next_at_once_ = false;  // the new cycle is the one a capture asked for
            break;
        case Phase::Triggering:
        case Phase::Collecting:
            run_next_at_once_ = run;  // the sequence and its kept frames complete first
            break;
    }
    advance(now, out);
}

Actions CaptureCycle::set_encoder_backlog(bool over, TimePoint now) {
    backlog_.set_over(over, now);
    return on_tick(now);
}

Actions CaptureCycle::set_hold(bool held, const std::string& reason, TimePoint now) {
    Actions out;
    advance(now, out);
    if (held == held_) return out;
    held_ = held;
    if (held) rest_.reset();  // homing or a fault: the rest is not proven any more
    // Collecting: the frames were taken before the hold and the cycle moves nothing.
    if (held && phase_ != Phase::Waiting && phase_ != Phase::Collecting) {
        abort_cycle("capture held: " + reason, out);
        run_next_at_once_ = false;
        next_start_ = now;  // due at once when released
    } else if (!held && started_ && mode_ != ControlMode::Pause) {
        next_start_ = now;
    }
    advance(now, out);
    return out;
}

std::optional<double> CaptureCycle::goal() const {
    if (mode_ == ControlMode::Point) return target_;
    if (mode_ == ControlMode::Sweep) return plan_.heading();
    return std::nullopt;  // pause
}

bool CaptureCycle::resume_due(TimePoint now) const {
    return started_ && mode_ == ControlMode::Point && resume_at_ && now >= *resume_at_;
}

Actions CaptureCycle::capture_now(TimePoint now) {
    Actions out;
    advance(now, out);
    if (!started_) return out;
    if (phase_ == Phase::Waiting) {
        next_start_ = now;
    } else {
        run_next_at_once_ = true;
    }
    advance(now, out);
    return out;
}

Actions CaptureCycle::reconfigure(CycleSettings settings, TimePoint now) {
    pending_ = validated_cycle_settings(settings);  // throws before anything changed
    if (phase_ == Phase::Waiting) {
        apply_pending();
        // The interval is start to start: re-time the waiting cycle with the new one.
        if (next_start_ && cycle_ > 0 && !run_next_at_once_)
            next_start_ = std::max(now, cycle_started_ + s_.interval);
    }
    return on_tick(now);
}

Actions CaptureCycle::break_rest(TimePoint now) {
    rest_.reset();
    return on_tick(now);  // a cycle waiting on the rest sends its stop request now
}

void CaptureCycle::apply_pending() {
    if (!pending_) return;
    rest_.reset();  // proven under the old tolerances: prove it again under the new ones
    if (!(pending_->plan == s_.plan)) {
        plan_ = SweepPlan(pending_->plan);
        arrived_at_.reset();
    }
    if (pending_->backlog_wait != s_.backlog_wait) backlog_ = BacklogWait(pending_->backlog_wait);
    s_ = std::move(*pending_);
    pending_.reset();
}

}  // namespace fg
