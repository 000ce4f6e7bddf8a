#pragma once
// The motor controller's health, judged from its telemetry: the faults that make the
// gimbal's position untrustworthy, and environment warnings that do not.
//
// | fault          | raised when                                        | cleared when |
// |----------------|----------------------------------------------------|---------------------------------------|
// | stall          | a line has sgt_stat = 1                            | clear_samples lines in a
// row without  | | deviation      | a line has deviation_warn = 1                      |   it | |
// position_error | a line at rest (is_moving says stationary) has      | | |                |
// |Xerr| > xerr_max (while driving Xerr is lag)    |                                       | |
// stop_timeout   | on_stop_timeout(): a cycle's target not reached    | clear_samples lines in a
// row that say | |                |   within the stop timeout                          | stationary
// | | telemetry_stale| no valid line for stale_after                      | the next valid line |
//
// | warning        | raised when a line has             | cleared when a line has |
// |----------------|------------------------------------|-------------------------|
// | temp_high      | temp > temp_max_c                  | temp <= temp_max_c      |
// | humid_high     | humid > humid_max_pct              | humid <= humid_max_pct  |
// | fan_high       | fan_pwm >= fan_max_pwm             | fan_pwm < fan_max_pwm   |
//
// The position is trusted while no fault is active. Every change (raised, cleared,
// trust lost or regained) comes back as one HealthEvent with a log-ready message.
// Time is passed in; the app arms one timer at next_deadline() for the staleness check.
// Not thread-safe: the control thread owns it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/telemetry.hpp"
#include "core/time.hpp"

namespace fg {

enum class Fault { Stall, Deviation, PositionError, StopTimeout, TelemetryStale };
enum class Warning { TempHigh, HumidHigh, FanHigh };

/// "stall", "deviation", "position_error", "stop_timeout", "telemetry_stale".
const char* to_string(Fault f);
/// "temp_high", "humid_high", "fan_high".
const char* to_string(Warning w);

struct HealthSettings {
    int stationary_is_moving = 1;    ///< [motion] stationary_is_moving
    Millis stale_after{2000};        ///< [health] telemetry_stale_s
    std::int64_t xerr_max = 500;     ///< [health] xerr_max, counts
    int clear_samples = 5;           ///< [health] clear_samples
    double temp_max_c = 60.0;        ///< [health] temp_max_c
    double humid_max_pct = 90.0;     ///< [health] humid_max_pct
    std::int64_t fan_max_pwm = 255;  ///< [health] fan_max_pwm
};

struct HealthEvent {
    enum class Kind {
        FaultRaised,
        FaultCleared,
        WarningRaised,
        WarningCleared,
        TrustLost,
        TrustRegained
    };
    Kind kind;
    std::string message;  ///< one log line: what happened and the value that caused it
};

using HealthEvents = std::vector<HealthEvent>;

class MotorHealth {
  public:
    /// Throws std::invalid_argument for a stale_after <= 0, xerr_max < 0, clear_samples < 1.
    explicit MotorHealth(HealthSettings settings, TimePoint now);

    HealthEvents on_telemetry(const MotorTelemetry& t, TimePoint now);
    /// A cycle aborted because the gimbal was not stationary within the stop timeout.
    HealthEvents on_stop_timeout(const std::string& reason, TimePoint now);
    /// Checks staleness; idempotent.
    HealthEvents on_tick(TimePoint now);
    /// Live reload: new thresholds from the next telemetry line on; active faults and
    /// warnings stay until a line judged by the new thresholds clears them. Throws like
    /// the constructor.
    void reconfigure(HealthSettings settings);
    /// When the telemetry goes stale unless a line arrives first; nullopt once stale.
    std::optional<TimePoint> next_deadline() const;

    bool position_trusted() const { return active_.empty(); }
    std::vector<Fault> faults() const { return active_; }
    std::vector<Warning> warnings() const { return warnings_; }
    /// The message of the fault that made the position untrusted most recently.
    const std::string& last_fault() const { return last_fault_; }

  private:
    bool active(Fault f) const;
    void raise(Fault f, std::string message, HealthEvents& out);
    void clear(Fault f, std::string message, HealthEvents& out);
    /// A raise's message, built only when a fault or warning is raised: every telemetry
    /// line (20 a second, paused or not) is checked, and formatting the messages of
    /// faults that did not happen was a tenth of an idle daemon's CPU (docs/performance.md).
    using Message = std::string (*)(const MotorTelemetry& t, const HealthSettings& s);
    void track(Fault f, bool bad, int& good_run, const MotorTelemetry& t, Message what,
               HealthEvents& out);
    void check_warning(Warning w, bool bad, const MotorTelemetry& t, Message what,
                       HealthEvents& out);

    HealthSettings s_;
    TimePoint last_line_;
    std::vector<Fault> active_;
    std::vector<Warning> warnings_;
    std::string last_fault_;
    int good_stall_ = 0;
    int good_deviation_ = 0;
    int good_xerr_ = 0;
    int good_stationary_ = 0;
};

}  // namespace fg
