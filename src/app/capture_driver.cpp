#include "app/capture_driver.hpp"

#include <chrono>
#include <type_traits>

namespace fg {

namespace {

UnixMs unix_now_ms() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

CaptureDriver::CaptureDriver(boost::asio::io_context& io, CycleSettings settings, Hooks hooks)
    : cycle_(settings), hooks_(std::move(hooks)), timer_(io) {}

void CaptureDriver::start(ControlMode mode, std::optional<double> target_deg) {
    running_ = true;
    execute(cycle_.start(mode, target_deg, Clock::now()));
}

void CaptureDriver::on_telemetry(const MotorTelemetry& t) {
    if (!running_) return;
    execute(cycle_.on_telemetry(t, Clock::now()));
}

void CaptureDriver::set_mode(ControlMode mode, std::optional<double> target_deg) {
    if (!running_) return;
    execute(cycle_.set_mode(mode, target_deg, Clock::now()));
}

void CaptureDriver::capture_now() {
    if (!running_) return;
    execute(cycle_.capture_now(Clock::now()));
}

void CaptureDriver::stop() {
    running_ = false;
    timer_.cancel();
}

void CaptureDriver::execute(const Actions& actions) {
    for (const auto& a : actions) {
        std::visit(
            [this](const auto& act) {
                using T = std::decay_t<decltype(act)>;
                if constexpr (std::is_same_v<T, action::SendCommand>) {
                    hooks_.send_line(encode_command(act.command));
                } else if constexpr (std::is_same_v<T, action::Trigger>) {
                    TriggerTag tag = act.tag;
                    tag.unix_ms = unix_now_ms();
                    hooks_.trigger_all(tag);
                } else if constexpr (std::is_same_v<T, action::CycleFinished>) {
                    hooks_.on_finished(act.cycle);
                } else {
                    hooks_.on_aborted(act.cycle, act.reason);
                }
            },
            a);
    }
    rearm();
}

// Runs on the control thread. One timer, re-armed after every event, so the
// process sleeps until the cycle's next deadline.
void CaptureDriver::rearm() {
    timer_.cancel();
    if (!running_) return;
    const auto deadline = cycle_.next_deadline();
    if (!deadline) return;
    timer_.expires_at(*deadline);
    timer_.async_wait([this](const boost::system::error_code& ec) {
        if (!ec) on_timer();
    });
}

void CaptureDriver::on_timer() {
    if (!running_) return;
    execute(cycle_.on_tick(Clock::now()));
}

}  // namespace fg
