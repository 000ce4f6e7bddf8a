#include "core/capture_cycle.hpp"

#include <algorithm>
#include <cassert>

#include "core/cycle_messages.hpp"
#include "core/heading.hpp"
#include "core/stationary_rule.hpp"

namespace fg {

CaptureCycle::CaptureCycle(CycleSettings settings)
    : s_(validated_cycle_settings(settings)), plan_(s_.plan), backlog_(s_.backlog_wait) {}

Actions CaptureCycle::start(ControlMode mode, std::optional<double> target_deg, TimePoint now) {
    if (started_) return set_mode(mode, target_deg, now);
    assert(!target_deg || (*target_deg >= 0.0 && *target_deg < 360.0));
    started_ = true;
    mode_ = mode;
    if (target_deg) target_ = *target_deg;
    if (mode_ != ControlMode::Pause) next_start_ = now;
    Actions out;
    advance(now, out);
    return out;
}

Actions CaptureCycle::on_telemetry(const MotorTelemetry& t, TimePoint now) {
    Actions out;
    last_ = t;
    rest_.on_line(t, now, s_);  // before advance(): a line may break the rest a cycle reuses
    const bool stopping_before = phase_ == Phase::Stopping;
    const std::uint64_t requests_before = requests_;
    advance(now, out);
    // A sample that arrives in the call that issued the stop request (or a leg's kd)
    // was measured before the controller saw it: it does not count.
    if (phase_ == Phase::Stopping && stopping_before && requests_ == requests_before) {
        samples_.push_back(t.hdg);
        while (samples_.size() > static_cast<std::size_t>(s_.stable_samples))
            samples_.pop_front();
        advance(now, out);
    }
    return out;
}

Actions CaptureCycle::on_tick(TimePoint now) {
    Actions out;
    advance(now, out);
    return out;
}

// The kept-frame hooks change only what Collecting waits for; advance() decides.
Actions CaptureCycle::on_kept_triggered(std::uint64_t cycle,
                                        const std::vector<std::string>& cameras, TimePoint now) {
    kept_.expect(cycle, cameras);
    return on_tick(now);
}

Actions CaptureCycle::on_kept_answered(std::uint64_t cycle, const std::string& camera,
                                       TimePoint now) {
    kept_.answered(cycle, camera);
    return on_tick(now);
}

Actions CaptureCycle::on_camera_gone(const std::string& camera, TimePoint now) {
    kept_.gone(camera);
    return on_tick(now);
}

std::optional<TimePoint> CaptureCycle::next_deadline() const {
    if (!started_) return std::nullopt;
    const std::optional<TimePoint> resume = mode_ == ControlMode::Point ? resume_at_ : std::nullopt;
    const auto or_resume = [&](TimePoint at) { return resume ? std::min(*resume, at) : at; };
    switch (phase_) {
        case Phase::Waiting:
            // paused / held / no heading yet: only the resume time, if any
            if (!next_start_ || !can_start() || held_) return resume;
            // A due cycle waiting for the encoders: until the wait's bound.
            return or_resume(backlog_.deadline().value_or(*next_start_));
        case Phase::Stopping: {
            // A reused rest waits for a line; without one by then, it sends the stop.
            if (reusing_) return or_resume(rest_.expiry(s_));
            // Until stop_delay has been checked once, its expiry may start the
            // triggers; after that only telemetry or the timeout can change anything.
            const TimePoint delay_at = stop_requested_ + s_.stop_delay;
            return or_resume(last_now_ < delay_at ? delay_at : stop_requested_ + s_.stop_timeout);
        }
        case Phase::Triggering:
            return or_resume(next_trigger_at_);
        case Phase::Collecting:
            return or_resume(kept_.deadline());
    }
    return std::nullopt;
}

// Carries out everything due at `now`, in order, until nothing more is.
void CaptureCycle::advance(TimePoint now, Actions& out) {
    last_now_ = std::max(last_now_, now);
    if (resume_due(now)) {
        resume_at_.reset();
        out.emplace_back(action::ResumedSweep{});
        change_mode(ControlMode::Sweep, std::nullopt, now, out);  // advances itself
        return;
    }
    for (;;) {
        bool progressed = false;
        switch (phase_) {
            case Phase::Waiting:
                progressed = try_start(now, out);
                break;
            case Phase::Stopping:
                progressed = check_stop(now, out);
                break;
            case Phase::Triggering:
                progressed = fire_due_trigger(now, out);
                break;
            case Phase::Collecting:
                progressed = check_collected(now, out);
                break;
        }
        if (!progressed) return;
    }
}

bool CaptureCycle::can_start() const {
    if (mode_ == ControlMode::Pause) return true;
    // A limited mount's route depends on where the gimbal is: wait for a heading.
    const bool drives = mode_ == ControlMode::Point || plan_.kind() == SweepKind::Headings;
    if (drives && s_.travel.travel == Travel::Limited && !last_) return false;
    return mode_ != ControlMode::Point || target_.has_value() || last_.has_value();
}

bool CaptureCycle::try_start(TimePoint now, Actions& out) {
    if (!started_ || held_ || !next_start_ || *next_start_ > now || !can_start()) {
        backlog_.not_due(now);
        return false;
    }
    if (!backlog_.may_start(now)) return false;
    begin_cycle(now, out);
    return true;
}

void CaptureCycle::begin_cycle(TimePoint now, Actions& out) {
    apply_pending();
    ++cycle_;
    phase_ = Phase::Stopping;
    next_start_.reset();
    cycle_started_ = now;
    stop_requested_ = now;
    samples_.clear();
    legs_.clear();
    ++requests_;
    cycle_mode_ = mode_;
    switch (mode_) {
        case ControlMode::Sweep:
            if (const auto h = plan_.heading()) {
                request_stop(*h, now, out);
            } else {
                rest_.reset();
                out.emplace_back(action::SendCommand{cmd::Stop{}});
            }
            break;
        case ControlMode::Point:
            // Never given a target: hold where the gimbal is, and keep holding there.
            if (!target_) target_ = normalize_heading(last_->hdg);
            request_stop(*target_, now, out);
            break;
        case ControlMode::Pause:
            break;  // capture_now: shoot where it stands
    }
}

// Rest reuse (core/rest_watch.hpp): still at this heading since the last verdict, with
// no command sent since, the cycle asks for no stop and waits for one fresh line only.
void CaptureCycle::request_stop(double goal, TimePoint now, Actions& out) {
    const double at = normalize_heading(goal);
    if (s_.reuse_rest && rest_.holds(at, now, s_)) {
        reusing_ = true;
        legs_.push_back(at);
        return;
    }
    send_first_leg(goal, out);
}

void CaptureCycle::send_first_leg(double goal, Actions& out) {
    rest_.reset();  // a motor command: whatever was proven before it is not
    const double from = last_ ? last_->hdg : goal;
    for (double h : route(from, goal, s_.travel))
        legs_.push_back(h);
    out.emplace_back(action::SendCommand{cmd::DriveTo{legs_.front()}});
}

// At rest at an intermediate heading of a limited-mount route: send the next leg,
// which is a new stop request with its own delay and timeout.
bool CaptureCycle::next_leg(TimePoint now, Actions& out) {
    legs_.pop_front();
    rest_.reset();
    stop_requested_ = now;
    samples_.clear();
    ++requests_;
    out.emplace_back(action::SendCommand{cmd::DriveTo{legs_.front()}});
    return true;
}

bool CaptureCycle::check_stop(TimePoint now, Actions& out) {
    if (reusing_) return check_rest(now, out);
    if (now >= stop_requested_ + s_.stop_timeout) {
        abort_cycle(
            stop_timeout_reason(s_.stop_timeout, samples_.empty(), last_, commanded_heading()), out,
            true);
        if (cycle_mode_ == ControlMode::Sweep) {
            plan_.skip();  // an unreachable heading must not stall the whole sweep
            arrived_at_.reset();
        }
        end_cycle(now);
        return true;
    }
    if (now < stop_requested_ + s_.stop_delay || !stationary()) return false;
    if (legs_.size() > 1) return next_leg(now, out);
    if (const auto at = commanded_heading()) {
        rest_.at_rest(*at, samples_.back(), now);
    } else {
        rest_.reset();  // after `p` the daemon does not know where the gimbal should be
    }
    return begin_triggers(now);
}

// A reused rest: the first fresh line that keeps it starts the triggers; a line that
// broke it, a break_rest() or telemetry silent for stop_timeout sends the stop after all.
bool CaptureCycle::check_rest(TimePoint now, Actions& out) {
    const double goal = legs_.front();
    if (rest_.holds(goal, now, s_)) return rest_.fresh(now, s_) && begin_triggers(now);
    reusing_ = false;
    legs_.clear();
    stop_requested_ = now;
    samples_.clear();
    ++requests_;
    send_first_leg(goal, out);
    return true;
}

bool CaptureCycle::begin_triggers(TimePoint now) {
    reusing_ = false;
    if (cycle_mode_ == ControlMode::Sweep && plan_.capture() == 0) arrived_at_ = now;
    phase_ = Phase::Triggering;
    next_trigger_index_ = 0;
    next_trigger_at_ = now;  // the first trigger at the moment stationary is detected
    return true;
}

bool CaptureCycle::stationary() const {
    return last_ && is_stationary(samples_, *last_, commanded_heading(), s_);
}

std::optional<double> CaptureCycle::commanded_heading() const {
    if (legs_.empty()) return std::nullopt;  // `p`: the controller picks the next stop
    return legs_.front();
}

bool CaptureCycle::fire_due_trigger(TimePoint now, Actions& out) {
    if (now < next_trigger_at_) return false;
    TriggerTag tag;
    tag.cycle = cycle_;
    tag.index = next_trigger_index_;
    tag.keep = next_trigger_index_ == s_.settle_frames;
    tag.heading_deg = last_ ? last_->hdg : 0.0;
    out.emplace_back(action::Trigger{tag});
    if (tag.keep) {
        rest_.kept_triggered(now);
        phase_ = Phase::Collecting;
        kept_.begin(cycle_, now, s_.kept_frame_wait);
    } else {
        ++next_trigger_index_;
        // From now, not from the planned time: a late timer never squeezes triggers.
        next_trigger_at_ = now + s_.trigger_spacing;
    }
    return true;
}

// Collecting: the gimbal stays until every kept frame answered or the wait is over.
bool CaptureCycle::check_collected(TimePoint now, Actions& out) {
    if (!kept_.done(now)) return false;
    out.emplace_back(action::CycleFinished{cycle_, kept_.missing()});
    end_cycle(now, due_after_capture(now));
    return true;
}

Actions CaptureCycle::on_send_failed(const std::string& reason, TimePoint now) {
    Actions out;
    advance(now, out);
    // Nothing of this cycle waits on a move (a reused rest sent none).
    if (phase_ != Phase::Stopping || reusing_) return out;
    abort_cycle("motor command not sent: " + reason, out);
    end_cycle(now);
    // Never at once: the port stays closed for a while, and a retry loop would spin.
    if (next_start_) next_start_ = std::max(*next_start_, now + kSendRetry);
    advance(now, out);
    return out;
}

void CaptureCycle::abort_cycle(std::string reason, Actions& out, bool stop_timeout) {
    out.emplace_back(action::CycleAborted{cycle_, std::move(reason), stop_timeout});
    phase_ = Phase::Waiting;
    samples_.clear();
    legs_.clear();
    reusing_ = false;
    rest_.reset();
}

// After a kept frame: the plan moves on (the next stop no sooner than the dwell after
// arriving), or the next capture at the same heading starts at once.
TimePoint CaptureCycle::due_after_capture(TimePoint now) {
    TimePoint due = std::max(now, cycle_started_ + s_.interval);
    if (cycle_mode_ != ControlMode::Sweep) return due;
    const Millis dwell = plan_.dwell();
    if (!plan_.on_captured()) return now;
    if (arrived_at_) due = std::max(due, *arrived_at_ + dwell);
    arrived_at_.reset();
    return due;
}

// Schedules the next cycle after one finished or timed out.
void CaptureCycle::end_cycle(TimePoint now, std::optional<TimePoint> due) {
    phase_ = Phase::Waiting;
    reusing_ = false;
    samples_.clear();
    legs_.clear();
    if (run_next_at_once_) {
        run_next_at_once_ = false;
        next_start_ = now;
    } else if (mode_ == ControlMode::Pause) {
        next_start_.reset();
    } else {
        next_start_ = due.value_or(std::max(now, cycle_started_ + s_.interval));
    }
}

}  // namespace fg
