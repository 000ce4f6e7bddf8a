#include "tools/bench_table/pty_controller.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "core/telemetry_codec.hpp"
#include "io/wall_clock.hpp"

namespace fg::bench {

using SteadyClock = std::chrono::steady_clock;

PtyController::PtyController(double heading_deg, std::chrono::milliseconds period,
                             std::chrono::milliseconds moving_for)
    : heading_(heading_deg), period_(period), moving_for_(moving_for) {
    thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
}

PtyController::~PtyController() {
    thread_.request_stop();
    if (thread_.joinable()) thread_.join();
}

std::vector<std::int64_t> PtyController::stationary_writes() const {
    const std::lock_guard lock(mutex_);
    return writes_;
}

std::uint64_t PtyController::commands() const {
    const std::lock_guard lock(mutex_);
    return commands_;
}

void PtyController::read_commands(SteadyClock::time_point now) {
    char buf[256];
    for (;;) {
        const ssize_t n = ::read(pty_.master_fd(), buf, sizeof buf);
        if (n <= 0) return;  // EAGAIN: nothing more now (the master is non-blocking)
        partial_.append(buf, static_cast<std::size_t>(n));
        for (auto nl = partial_.find('\n'); nl != std::string::npos; nl = partial_.find('\n')) {
            const bool command = partial_.find_first_not_of("\r\n ") < nl;
            partial_.erase(0, nl + 1);
            if (!command) continue;
            moving_until_ = now + moving_for_;
            const std::lock_guard lock(mutex_);
            ++commands_;
        }
    }
}

// A line every period_, on a steady schedule: the telemetry stream of a real controller.
void PtyController::run(std::stop_token stop) {
    auto next = SteadyClock::now();
    MotorTelemetry t;
    t.hdg = heading_;
    t.Xenc = std::llround(heading_ * 100.0);
    t.sgt_val = 420;
    t.humid = 40.0;
    t.temp = 24.0;
    t.fan_pwm = 80;
    while (!stop.stop_requested()) {
        const auto now = SteadyClock::now();
        read_commands(now);
        const bool moving = now < moving_until_;
        t.is_moving = moving ? 0 : 1;
        t.control_status = moving ? 1 : 0;
        const std::string line = format_telemetry(t) + "\r\n";
        const std::int64_t written_at = unix_now_us();
        pty_.write_or_drop(line);
        if (!moving) {
            const std::lock_guard lock(mutex_);
            writes_.push_back(written_at);
        }
        next += period_;
        std::this_thread::sleep_until(std::max(next, SteadyClock::now()));
    }
}

std::vector<double> reaction_latencies_ms(const std::vector<std::int64_t>& line_writes_us,
                                          const std::vector<std::int64_t>& triggers_us) {
    std::vector<std::int64_t> writes = line_writes_us;
    std::sort(writes.begin(), writes.end());
    std::vector<double> out;
    for (const std::int64_t trig : triggers_us) {
        const auto it = std::upper_bound(writes.begin(), writes.end(), trig);
        if (it == writes.begin()) continue;
        out.push_back(static_cast<double>(trig - *std::prev(it)) / 1000.0);
    }
    return out;
}

}  // namespace fg::bench
