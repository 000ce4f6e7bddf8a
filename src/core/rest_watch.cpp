#include "core/rest_watch.hpp"

#include "core/heading_spread.hpp"

namespace fg {

void RestWatch::at_rest(double commanded, double heading, TimePoint now) {
    anchor_ = heading;
    commanded_ = commanded;
    last_line_ = now;
    fresh_ = false;
}

void RestWatch::on_line(const MotorTelemetry& t, TimePoint now, const CycleSettings& s) {
    if (!commanded_) return;
    const bool still =
        now < last_line_ + s.stop_timeout && t.is_moving == s.stationary_is_moving &&
        circular_distance_deg(t.hdg, anchor_) <= s.heading_tolerance_deg + kHeadingEpsilon &&
        circular_distance_deg(t.hdg, *commanded_) <= s.arrival_tolerance_deg + kHeadingEpsilon;
    if (!still) {
        reset();
        return;
    }
    last_line_ = now;
    fresh_ = true;
}

bool RestWatch::fresh(TimePoint now, const CycleSettings& s) const {
    if (!commanded_) return false;
    const bool young = s.rest_line_max_age.count() > 0 && now > kept_at_ &&
                       now - last_line_ <= s.rest_line_max_age;
    return fresh_ || young;
}

bool RestWatch::holds(double commanded, TimePoint now, const CycleSettings& s) const {
    return commanded_ && *commanded_ == commanded && now < expiry(s);
}

}  // namespace fg
