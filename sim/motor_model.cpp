#include "sim/motor_model.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <system_error>

#include "core/sweep_plan_travel.hpp"
#include "core/text.hpp"

namespace fg {

namespace {

constexpr auto kStep = std::chrono::milliseconds(1);  // integration step
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kTrackingLagS = 0.02;  // Xerr while driving: the loop lags ~20 ms behind
constexpr double kTempPeriodS = 600.0;
constexpr double kHumidPeriodS = 900.0;

double seconds(Clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

/// "kd<h>": the number after kd, parsed whole and finite, or nothing.
std::optional<double> parse_kd(std::string_view line) {
    if (line.size() < 3 || line.substr(0, 2) != "kd") return std::nullopt;
    const std::string_view num = line.substr(2);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), value);
    if (ec != std::errc{} || end != num.data() + num.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

bool is_homing_step(std::string_view line) {
    return line == "r" || line == "e" || line == "q" || line == "y" || line == "ud56";
}

double sign(double x) {
    return x < 0.0 ? -1.0 : 1.0;
}

}  // namespace

double shortest_delta(double from, double to) {
    double d = normalize_heading(to - from);  // [0, 360)
    if (d > 180.0) d -= 360.0;
    return d;
}

MotorModel::MotorModel(const Config::Sim& physics, int stationary_is_moving,
                       double start_heading_deg, TimePoint start)
    : physics_(physics), stationary_(stationary_is_moving ? 1 : 0), start_(start) {
    if (!(physics.slew_deg_s > 0.0) || !(physics.accel_deg_s2 > 0.0) || !(physics.step_deg > 0.0) ||
        physics.settle_ms < 0) {
        throw std::invalid_argument(
            "MotorModel: slew_deg_s, accel_deg_s2 and step_deg must be > 0, settle_ms >= 0");
    }
    axis_.pos = axis_.target = normalize_heading(start_heading_deg);
    axis_.t = start;
}

void MotorModel::command(std::string_view raw, TimePoint now) {
    advance(now);
    const std::string_view line = trim(raw);
    if (line.empty()) return;
    commands_.emplace_back(line);
    if (commands_.size() > kCommandHistory) commands_.pop_front();
    if (!apply(line)) ++unknown_;
}

bool MotorModel::apply(std::string_view line) {
    if (line == "p") {
        if (travel_.travel == Travel::Continuous) {
            drive_to_unwrapped(axis_.target + physics_.step_deg);
            return true;
        }
        // Past the cable limit: back to the other limit, the long way.
        double next = normalize_heading(axis_.target + physics_.step_deg);
        if (unreachable_reason(next, travel_)) next = travel_.limit_min_deg;
        drive_to_unwrapped(axis_.target +
                           travel_delta(normalize_heading(axis_.target), next, travel_));
        return true;
    }
    if (const auto h = parse_kd(line)) {
        drive_to_unwrapped(axis_.pos + travel_delta(normalize_heading(axis_.pos), *h, travel_));
        return true;
    }
    if (is_homing_step(line)) {
        homing_.emplace_back(line);
        return true;
    }
    return false;
}

void MotorModel::drive_to_unwrapped(double target) {
    axis_.target = target;
    // Already there and at rest: nothing moves, so nothing settles again.
    if (!axis_.stepping && std::abs(target - axis_.pos) < 1e-9) return;
    axis_.stepping = true;
    axis_.stopped_at.reset();
}

void MotorModel::set_faults(const SimFaults& faults, TimePoint now) {
    advance(now);
    faults_ = faults;
}

void MotorModel::advance(TimePoint now) {
    if (faults_.stall) {  // stalled: the axis holds, a pending move waits
        axis_.vel = 0.0;
        if (axis_.t < now) axis_.t = now;
        return;
    }
    while (axis_.stepping && axis_.t < now) {
        const auto dt = std::min<Clock::duration>(kStep, now - axis_.t);
        axis_.t += dt;
        step(seconds(dt));
    }
    if (axis_.t < now) axis_.t = now;
}

// One integration step: steer the velocity towards the braking curve
// v = sqrt(2 a d), capped at the slew rate, changing it by at most a * dt.
void MotorModel::step(double dt) {
    const double a = physics_.accel_deg_s2;
    const double d = axis_.target - axis_.pos;
    const double v_wanted =
        sign(d) * std::min(physics_.slew_deg_s, std::sqrt(2.0 * a * std::abs(d)));
    axis_.vel += std::clamp(v_wanted - axis_.vel, -a * dt, a * dt);
    const double move = axis_.vel * dt;
    const bool arrives =
        std::abs(d) < 1e-12 || (sign(move) == sign(d) && std::abs(move) >= std::abs(d));
    if (!arrives) {
        axis_.pos += move;
        return;
    }
    // Stop exactly on the target and fold the unwrapped scale back into [0, 360).
    axis_.pos = axis_.target = normalize_heading(axis_.target);
    axis_.vel = 0.0;
    axis_.stepping = false;
    axis_.stopped_at = axis_.t;
}

double MotorModel::settle_offset(TimePoint now) const {
    if (axis_.stepping || !axis_.stopped_at || physics_.settle_ms <= 0) return 0.0;
    const double tau = seconds(now - *axis_.stopped_at);
    const double settle_s = physics_.settle_ms / 1000.0;
    if (tau < 0.0 || tau >= settle_s) return 0.0;
    // Decays to 1 % of the first swing by the end of settle_ms, then the axis rests.
    const double decay = std::log(100.0) / settle_s;
    return kSettleAmplitudeDeg * std::exp(-decay * tau) *
           std::sin(kTwoPi * kSettleFrequencyHz * tau);
}

double MotorModel::heading(TimePoint now) const {
    return normalize_heading(axis_.pos + settle_offset(now));
}

double MotorModel::target() const {
    return normalize_heading(axis_.target);
}

MotorTelemetry MotorModel::telemetry(TimePoint now) const {
    MotorTelemetry t;
    const double offset = settle_offset(now);
    const double hdg = heading(now);
    const double since_start = seconds(now - start_);
    const double speed = std::abs(axis_.vel) / physics_.slew_deg_s;  // 0..1
    t.Xenc = std::llround(hdg * kCountsPerDeg) % std::llround(360.0 * kCountsPerDeg);
    t.Xerr = std::llround((axis_.vel * kTrackingLagS - offset) * kCountsPerDeg);
    // StallGuard reads high when unloaded and falls with speed; a small ripple keeps it alive.
    t.sgt_val = std::llround(420.0 - 160.0 * speed + 6.0 * std::sin(since_start * 7.3));
    t.sgt_stat = faults_.stall ? 1 : 0;
    if (faults_.stall) t.sgt_val = 0;
    t.is_moving = axis_.stepping ? 1 - stationary_ : stationary_;
    t.control_status = axis_.stepping ? 1 : (offset != 0.0 ? 2 : 0);
    t.hdg = hdg;
    t.deviation_warn = faults_.deviation ? 1 : 0;
    t.Xerr += faults_.xerr_offset;
    t.temp = faults_.temp_c.value_or(24.0 + 4.0 * std::sin(kTwoPi * since_start / kTempPeriodS));
    t.humid = 40.0 + 8.0 * std::sin(kTwoPi * since_start / kHumidPeriodS + 1.0);
    // The fan starts at 20 C and is full on at about 33 C.
    t.fan_pwm = std::clamp<std::int64_t>(std::llround((t.temp - 20.0) * 20.0), 0, 255);
    return t;
}

}  // namespace fg
