#pragma once
// The simulated pan axis of the motor controller: pure physics, time passed in.
//
// Motion follows a trapezoidal velocity profile (accelerate at accel_deg_s2 up to
// slew_deg_s, cruise, brake to stop exactly on the target), integrated in 1 ms steps so
// a new command mid-move simply re-targets from the current position and velocity.
// After the motor stops, the heading rings around the target with a decaying
// oscillation (kSettleAmplitudeDeg at first) for settle_ms, then rests exactly on it.
// The motor is "stepping" only while it drives: settling reports the stationary
// is_moving value, because the daemon's heading-stability rule is what covers it.
//
// Commands (one line each, a trailing '\r' or spaces tolerated):
// | line     | effect                                                         |
// |----------|----------------------------------------------------------------|
// | p        | advance step_deg (positive direction) from the current target  |
// | kd<h>    | drive to h (any finite number, taken modulo 360) the short way |
// |          | (limited travel: the way that avoids the cable stop)           |
// | r e q    | homing steps: recorded, no motion                              |
// | y        | homing step: recorded, no motion (no re-zero: Xenc = heading)  |
// | ud56     | homing step: recorded, no motion                               |
// | other    | ignored and counted (unknown_commands())                       |
// Empty lines are ignored and not counted. With limited travel `p` past limit_max goes
// back to limit_min (the long way) and kd to a heading beyond a limit stops at that limit.
// Injected faults (sim/sim_faults.hpp) change the telemetry; a stall freezes the axis.
//
// Not thread-safe: one owner (the simulator's io_context thread) calls everything.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"
#include "core/sweep_plan_types.hpp"
#include "core/telemetry.hpp"
#include "core/time.hpp"
#include "sim/sim_faults.hpp"

namespace fg {

class MotorModel {
  public:
    /// Encoder counts per degree of heading (Xenc = heading * this).
    static constexpr double kCountsPerDeg = 100.0;
    /// Peak deviation from the target when settling starts, degrees.
    static constexpr double kSettleAmplitudeDeg = 0.3;
    /// Ringing frequency of the settling oscillation, Hz.
    static constexpr double kSettleFrequencyHz = 8.0;
    /// Most recent command lines kept by commands().
    static constexpr std::size_t kCommandHistory = 1000;

    /// Throws std::invalid_argument when slew, accel or step is not positive or
    /// settle_ms is negative (the [sim] config check names the key; this guards bugs).
    MotorModel(const Config::Sim& physics, int stationary_is_moving, double start_heading_deg = 0.0,
               TimePoint start = {});

    /// Advances to `now`, then applies one command line (see the table above).
    void command(std::string_view line, TimePoint now);
    /// Moves the axis forward to `now`; a `now` in the past is ignored.
    void advance(TimePoint now);
    /// The telemetry line's values at `now` (motion as of the last advance, settling and
    /// drift evaluated at `now`; call advance(now) first for the exact state).
    MotorTelemetry telemetry(TimePoint now) const;

    /// The exact heading at `now`, degrees in [0, 360), settling included (what a camera sees).
    double heading(TimePoint now) const;
    /// Where the axis is going (or resting), degrees in [0, 360).
    double target() const;
    /// True while the motor drives (not while settling).
    bool stepping() const { return axis_.stepping; }

    /// Every non-empty command line received, oldest first (the last kCommandHistory).
    const std::deque<std::string>& commands() const { return commands_; }
    /// The homing lines (r, e, q, y, ud56) received, in order.
    const std::vector<std::string>& homing_steps() const { return homing_; }
    std::uint64_t unknown_commands() const { return unknown_; }

    /// The mount's travel (default continuous); takes effect from the next command.
    void set_travel(const TravelSettings& travel) { travel_ = travel; }
    /// Advances to `now`, then shows `faults` from then on.
    void set_faults(const SimFaults& faults, TimePoint now);
    const SimFaults& faults() const { return faults_; }

  private:
    /// Axis state on an unwrapped degree scale (positions may leave [0, 360) mid-move).
    struct Axis {
        double pos = 0.0;     ///< degrees, unwrapped
        double vel = 0.0;     ///< degrees/s, signed
        double target = 0.0;  ///< degrees, unwrapped
        bool stepping = false;
        TimePoint t{};                        ///< time this state is valid for
        std::optional<TimePoint> stopped_at;  ///< end of the last move: settling reference
    };

    bool apply(std::string_view line);
    void drive_to_unwrapped(double target);
    void step(double dt_s);
    double settle_offset(TimePoint now) const;

    Config::Sim physics_;
    int stationary_;
    TimePoint start_;
    Axis axis_;
    std::deque<std::string> commands_;
    std::vector<std::string> homing_;
    std::uint64_t unknown_ = 0;
    TravelSettings travel_;
    SimFaults faults_;
};

/// The signed shortest rotation from `from` to `to`, in (-180, 180].
double shortest_delta(double from, double to);

}  // namespace fg
