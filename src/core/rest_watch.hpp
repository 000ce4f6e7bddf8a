#pragma once
// Rest reuse (docs/capture-cycle.md "Rest reuse", an extension of DESIGN.md 2.4): whether
// the gimbal has provably stayed at rest since a capture cycle's stationary verdict, so
// that the next cycle at the same commanded heading may trigger without a new stop
// request. Proven means: no motor command since the verdict, every telemetry line since
// then still stationary (is_moving, within heading_tolerance_deg of the verdict's heading
// and arrival_tolerance_deg of the commanded one), no gap in telemetry as long as
// stop_timeout, and a line since the last kept trigger or one younger than
// rest_line_max_age (the controller is alive now, not only when the verdict was made).
//
// Pure; not thread-safe (the capture cycle owns it).

#include <optional>

#include "core/cycle_settings.hpp"
#include "core/telemetry.hpp"
#include "core/time.hpp"

namespace fg {

class RestWatch {
  public:
    /// A stationary verdict of a kd leg at `commanded` whose newest heading was `heading`
    /// (after a stop request: a reused cycle makes no new verdict, so the heading stays
    /// the first verdict's and a slow drift cannot creep on over reused cycles).
    void at_rest(double commanded, double heading, TimePoint now);
    /// The kept trigger went out: the next reuse needs a line received after it, or a
    /// young one at a later time (so one call can never chain cycles without end).
    void kept_triggered(TimePoint now) {
        fresh_ = false;
        kept_at_ = now;
    }
    /// Every telemetry line, in every phase, before the cycle acts on it.
    void on_line(const MotorTelemetry& t, TimePoint now, const CycleSettings& s);
    /// A motor command, a hold, a serial reopen, an abort or a reload: not proven any more.
    void reset() { commanded_.reset(); }

    /// At rest at `commanded` (normalised), and telemetry not silent for stop_timeout.
    bool holds(double commanded, TimePoint now, const CycleSettings& s) const;
    /// A line that kept the rest arrived after the last kept trigger, or the newest one
    /// is at most s.rest_line_max_age old (when that is not 0).
    bool fresh(TimePoint now, const CycleSettings& s) const;
    /// When the rest ends for want of telemetry (meaningful while it holds).
    TimePoint expiry(const CycleSettings& s) const { return last_line_ + s.stop_timeout; }

  private:
    std::optional<double> commanded_;  // none: no rest proven
    double anchor_ = 0.0;              // the first verdict's heading
    TimePoint last_line_{};
    TimePoint kept_at_{};  // the last kept trigger
    bool fresh_ = false;
};

}  // namespace fg
