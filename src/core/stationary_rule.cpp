#include "core/stationary_rule.hpp"

#include "core/heading_spread.hpp"

namespace fg {

bool is_stationary(const std::deque<double>& headings, const MotorTelemetry& last,
                   const std::optional<double>& commanded, const CycleSettings& s) {
    if (headings.size() < static_cast<std::size_t>(s.stable_samples)) return false;
    if (last.is_moving != s.stationary_is_moving) return false;
    if (circular_spread_deg(headings) > s.heading_tolerance_deg + kHeadingEpsilon) return false;
    // The newest counted sample, not `last`: the capture cycle also asks before it
    // counts a new line, and old still samples plus a new heading are not an arrival.
    return !commanded || circular_distance_deg(headings.back(), *commanded) <=
                             s.arrival_tolerance_deg + kHeadingEpsilon;
}

}  // namespace fg
