#include "core/motor_health.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace fg {
namespace {

// |v| without overflow: std::llabs(INT64_MIN) is undefined. The codec accepts only
// int32 Xerr (core/telemetry_codec.hpp), but MotorHealth takes any MotorTelemetry.
std::uint64_t magnitude(std::int64_t v) {
    return v < 0 ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

}  // namespace

const char* to_string(Fault f) {
    switch (f) {
        case Fault::Stall:
            return "stall";
        case Fault::Deviation:
            return "deviation";
        case Fault::PositionError:
            return "position_error";
        case Fault::StopTimeout:
            return "stop_timeout";
        case Fault::TelemetryStale:
            return "telemetry_stale";
    }
    return "?";
}

const char* to_string(Warning w) {
    switch (w) {
        case Warning::TempHigh:
            return "temp_high";
        case Warning::HumidHigh:
            return "humid_high";
        case Warning::FanHigh:
            return "fan_high";
    }
    return "?";
}

MotorHealth::MotorHealth(HealthSettings settings, TimePoint now) : s_(settings), last_line_(now) {
    if (s_.stale_after.count() <= 0 || s_.xerr_max < 0 || s_.clear_samples < 1) {
        throw std::invalid_argument(
            "motor health settings: stale_after must be > 0, xerr_max >= 0, clear_samples >= 1");
    }
}

void MotorHealth::reconfigure(HealthSettings settings) {
    s_ = MotorHealth(settings, last_line_).s_;  // the constructor's one check
}

HealthEvents MotorHealth::on_telemetry(const MotorTelemetry& t, TimePoint now) {
    HealthEvents out;
    last_line_ = now;
    if (active(Fault::TelemetryStale)) clear(Fault::TelemetryStale, "telemetry is back", out);
    track(
        Fault::Stall, t.sgt_stat == 1, good_stall_, t,
        [](const MotorTelemetry& l, const HealthSettings&) {
            return "stall detected (sgt_stat = 1, sgt_val = " + std::to_string(l.sgt_val) + ")";
        },
        out);
    track(
        Fault::Deviation, t.deviation_warn == 1, good_deviation_, t,
        [](const MotorTelemetry& l, const HealthSettings&) {
            return "position deviation (deviation_warn = 1, Xerr = " + std::to_string(l.Xerr) + ")";
        },
        out);
    // While driving, Xerr is the controller's tracking lag: judged only at rest.
    if (t.is_moving == s_.stationary_is_moving) {
        track(
            Fault::PositionError, magnitude(t.Xerr) > static_cast<std::uint64_t>(s_.xerr_max),
            good_xerr_, t,
            [](const MotorTelemetry& l, const HealthSettings& s) {
                return "position error Xerr = " + std::to_string(l.Xerr) +
                       " counts beyond xerr_max " + std::to_string(s.xerr_max) + " at rest";
            },
            out);
    }
    if (active(Fault::StopTimeout)) {
        good_stationary_ = t.is_moving == s_.stationary_is_moving ? good_stationary_ + 1 : 0;
        if (good_stationary_ >= s_.clear_samples) {
            clear(Fault::StopTimeout, "gimbal stationary again at " + num(t.hdg) + " deg", out);
        }
    }
    check_warning(
        Warning::TempHigh, t.temp > s_.temp_max_c, t,
        [](const MotorTelemetry& l, const HealthSettings& s) {
            return "temperature " + num(l.temp) + " C above temp_max_c " + num(s.temp_max_c);
        },
        out);
    check_warning(
        Warning::HumidHigh, t.humid > s_.humid_max_pct, t,
        [](const MotorTelemetry& l, const HealthSettings& s) {
            return "humidity " + num(l.humid) + " % above humid_max_pct " + num(s.humid_max_pct);
        },
        out);
    check_warning(
        Warning::FanHigh, t.fan_pwm >= s_.fan_max_pwm, t,
        [](const MotorTelemetry& l, const HealthSettings& s) {
            return "fan_pwm " + std::to_string(l.fan_pwm) + " at or above fan_max_pwm " +
                   std::to_string(s.fan_max_pwm);
        },
        out);
    return out;
}

HealthEvents MotorHealth::on_stop_timeout(const std::string& reason, TimePoint) {
    HealthEvents out;
    good_stationary_ = 0;
    if (!active(Fault::StopTimeout)) raise(Fault::StopTimeout, reason, out);
    return out;
}

HealthEvents MotorHealth::on_tick(TimePoint now) {
    HealthEvents out;
    if (!active(Fault::TelemetryStale) && now >= last_line_ + s_.stale_after) {
        raise(Fault::TelemetryStale,
              "no valid telemetry for " + std::to_string(s_.stale_after.count()) + " ms", out);
    }
    return out;
}

std::optional<TimePoint> MotorHealth::next_deadline() const {
    if (active(Fault::TelemetryStale)) return std::nullopt;
    return last_line_ + s_.stale_after;
}

bool MotorHealth::active(Fault f) const {
    return std::find(active_.begin(), active_.end(), f) != active_.end();
}

void MotorHealth::raise(Fault f, std::string message, HealthEvents& out) {
    const bool was_trusted = position_trusted();
    active_.push_back(f);
    message = std::string("motor fault ") + to_string(f) + ": " + message;
    last_fault_ = message;
    out.push_back({HealthEvent::Kind::FaultRaised, message});
    if (was_trusted) {
        out.push_back({HealthEvent::Kind::TrustLost,
                       "position not trusted (" + std::string(to_string(f)) + "): capture paused"});
    }
}

void MotorHealth::clear(Fault f, std::string message, HealthEvents& out) {
    active_.erase(std::find(active_.begin(), active_.end(), f));
    out.push_back({HealthEvent::Kind::FaultCleared,
                   std::string("motor fault ") + to_string(f) + " cleared: " + message});
    if (position_trusted()) {
        out.push_back({HealthEvent::Kind::TrustRegained, "position trusted again"});
    }
}

// A telemetry-flagged fault: raised on the first bad line, cleared after
// clear_samples good ones in a row.
void MotorHealth::track(Fault f, bool bad, int& good_run, const MotorTelemetry& t, Message what,
                        HealthEvents& out) {
    if (bad) {
        good_run = 0;
        if (!active(f)) raise(f, what(t, s_), out);
        return;
    }
    if (!active(f)) return;
    if (++good_run >= s_.clear_samples) {
        good_run = 0;
        clear(f, std::to_string(s_.clear_samples) + " good telemetry lines in a row", out);
    }
}

void MotorHealth::check_warning(Warning w, bool bad, const MotorTelemetry& t, Message what,
                                HealthEvents& out) {
    const auto it = std::find(warnings_.begin(), warnings_.end(), w);
    if (bad && it == warnings_.end()) {
        warnings_.push_back(w);
        out.push_back({HealthEvent::Kind::WarningRaised, std::string("motor controller warning ") +
                                                             to_string(w) + ": " + what(t, s_)});
    } else if (!bad && it != warnings_.end()) {
        warnings_.erase(it);
        out.push_back({HealthEvent::Kind::WarningCleared,
                       std::string("motor controller warning ") + to_string(w) + " cleared"});
    }
}

}  // namespace fg
