#include "app/capture_driver.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <type_traits>

#include "io/wall_clock.hpp"

namespace fg {

CaptureDriver::CaptureDriver(boost::asio::io_context& io, CycleSettings settings,
                             HealthSettings health, Hooks hooks)
    : cycle_(settings),
      health_settings_(health),
      health_(health, Clock::now()),
      hooks_(std::move(hooks)),
      timer_(io) {}

void CaptureDriver::start(ControlMode mode, std::optional<double> target_deg) {
    running_ = true;
    // The health clock starts now: staleness counts from when capture began.
    health_ = MotorHealth(health_settings_, Clock::now());
    execute(cycle_.set_hold(!hold_reason().empty(), hold_reason(), Clock::now()));
    execute(cycle_.start(mode, target_deg, Clock::now()));
}

void CaptureDriver::on_telemetry(const MotorTelemetry& t) {
    if (!running_) return;
    const auto now = Clock::now();
    event_at_ = now;
    handle(health_.on_telemetry(t, now));
    execute(cycle_.on_telemetry(t, now));
    event_at_.reset();
}

void CaptureDriver::set_mode(ControlMode mode, std::optional<double> target_deg) {
    if (!running_) return;
    execute(cycle_.set_mode(mode, target_deg, Clock::now()));
}

void CaptureDriver::capture_now() {
    if (!running_) return;
    execute(cycle_.capture_now(Clock::now()));
}

void CaptureDriver::reconfigure(CycleSettings settings, HealthSettings health) {
    MotorHealth(health, Clock::now());  // throws for bad thresholds before the cycle changes
    const Actions actions = cycle_.reconfigure(std::move(settings), Clock::now());
    health_settings_ = health;
    health_.reconfigure(health);
    if (running_) execute(actions);
}

void CaptureDriver::break_rest() {
    const Actions actions = cycle_.break_rest(Clock::now());
    if (running_) execute(actions);
}

void CaptureDriver::set_homing_hold(bool held) {
    homing_hold_ = held;
    update_hold();
}

void CaptureDriver::set_daemon_hold(std::string reason) {
    if (reason == daemon_hold_) return;
    if (reason.empty()) {
        spdlog::info("capture: released (was held: {})", daemon_hold_);
    } else {
        spdlog::warn("capture: held: {}", reason);
    }
    daemon_hold_ = std::move(reason);
    update_hold();
}

std::string CaptureDriver::hold_reason() const {
    if (homing_hold_) return "homing";
    if (health_.position_trusted()) return daemon_hold_;
    std::string r = "fault:";
    for (Fault f : health_.faults())
        r += std::string(r.back() == ':' ? " " : ", ") + to_string(f);
    return r;
}

void CaptureDriver::stop() {
    running_ = false;
    timer_.cancel();
}

void CaptureDriver::update_hold() {
    if (!running_) return;  // start() applies it
    const std::string reason = hold_reason();
    execute(cycle_.set_hold(!reason.empty(), reason, Clock::now()));
}

void CaptureDriver::handle(const HealthEvents& events) {
    bool trust_changed = false;
    bool regained = false;
    for (const HealthEvent& e : events) {
        using K = HealthEvent::Kind;
        const bool bad =
            e.kind == K::FaultRaised || e.kind == K::WarningRaised || e.kind == K::TrustLost;
        if (bad) {
            spdlog::warn("{}", e.message);
        } else {
            spdlog::info("{}", e.message);
        }
        trust_changed |= e.kind == K::TrustLost || e.kind == K::TrustRegained;
        regained |= e.kind == K::TrustRegained;
        if (hooks_.on_health) hooks_.on_health(e);
    }
    if (regained && rehome_on_recovery_ && hooks_.rehome) {
        spdlog::info(
            "motor health: re-homing before capture resumes ([health] rehome_on_recovery)");
        hooks_.rehome();  // sets the homing hold first, so capture stays held
    }
    if (trust_changed) update_hold();
}

void CaptureDriver::on_kept_answered(std::uint64_t cycle, const std::string& camera) {
    if (!running_) return;
    refresh_backlog();  // the frame just queued counts before the cycle ends
    execute(cycle_.on_kept_answered(cycle, camera, Clock::now()));
}

void CaptureDriver::on_encoder_progress() {
    if (running_) refresh_backlog();
}

void CaptureDriver::refresh_backlog() {
    if (!hooks_.encoder_over_mark) return;
    const bool over = hooks_.encoder_over_mark();
    if (over != cycle_.backlog().over()) execute(cycle_.set_encoder_backlog(over, Clock::now()));
}

void CaptureDriver::on_camera_gone(const std::string& camera) {
    if (!running_) return;
    execute(cycle_.on_camera_gone(camera, Clock::now()));
}

void CaptureDriver::execute(const Actions& actions) {
    ++depth_;
    Followups f;
    for (const auto& a : actions)
        apply(a, f);
    // After the actions, so the cycle hears of them in a state that has settled.
    if (f.kept) execute(cycle_.on_kept_triggered(f.kept->first, f.kept->second, Clock::now()));
    if (f.send_failed) execute(cycle_.on_send_failed(*f.send_failed, Clock::now()));
    // The fault may hold the cycle, which answers with more actions.
    if (f.timed_out) handle(health_.on_stop_timeout(*f.timed_out, Clock::now()));
    if (--depth_ == 0) rearm();
}

void CaptureDriver::apply(const CaptureAction& action, Followups& f) {
    std::visit(
        [&](const auto& act) {
            using T = std::decay_t<decltype(act)>;
            if constexpr (std::is_same_v<T, action::SendCommand>) {
                if (auto error = hooks_.send_line(encode_command(act.command))) {
                    f.send_failed = std::move(error);
                }
            } else if constexpr (std::is_same_v<T, action::Trigger>) {
                TriggerTag tag = act.tag;
                tag.unix_ms = unix_now_ms();
                if (tag.index == 0) {
                    const auto issued = Clock::now();
                    timing_.on_first_trigger(tag.cycle, event_at_.value_or(issued), issued,
                                             unix_now_us());
                }
                std::vector<std::string> took = hooks_.trigger_all(tag);
                if (tag.keep) f.kept.emplace(tag.cycle, std::move(took));
            } else if constexpr (std::is_same_v<T, action::CycleFinished>) {
                if (!act.missing.empty()) {
                    std::string names;
                    for (const auto& n : act.missing)
                        names += (names.empty() ? "" : ", ") + n;
                    spdlog::warn("cycle {}: no kept-frame answer from {} in time; moving on",
                                 act.cycle, names);
                }
                log_timing(act.cycle);
                hooks_.on_finished(act.cycle);
            } else if constexpr (std::is_same_v<T, action::CycleAborted>) {
                hooks_.on_aborted(act.cycle, act.reason);
                if (act.stop_timeout) f.timed_out = act.reason;
            } else {
                spdlog::info("sweep: resume_after expired, back to the automatic sweep");
                if (hooks_.on_resumed) hooks_.on_resumed();
            }
        },
        action);
}

void CaptureDriver::log_timing(std::uint64_t cycle) {
    const auto& s = cycle_.settings();
    const auto record =
        timing_.on_finished(cycle, Clock::now(), s.settle_frames * s.trigger_spacing);
    if (record) spdlog::debug("{}", format_cycle_timing(*record));
}

// Runs on the control thread. One timer, re-armed after every event, so the
// process sleeps until the earlier of the cycle's and the health check's deadlines.
void CaptureDriver::rearm() {
    timer_.cancel();
    if (!running_) return;
    auto deadline = cycle_.next_deadline();
    if (const auto h = health_.next_deadline()) deadline = deadline ? std::min(*deadline, *h) : *h;
    if (!deadline) return;
    timer_.expires_at(*deadline);
    timer_.async_wait([this](const boost::system::error_code& ec) {
        if (!ec) on_timer();
    });
}

void CaptureDriver::on_timer() {
    if (!running_) return;
    const auto now = Clock::now();
    event_at_ = now;
    ++depth_;
    handle(health_.on_tick(now));
    execute(cycle_.on_tick(now));
    if (--depth_ == 0) rearm();
    event_at_.reset();
}

}  // namespace fg
