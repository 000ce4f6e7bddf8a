#pragma once
// Heading arithmetic of the stationary rule (docs/serial-protocol.md "Stationary rule").
// Pure.

#include <deque>
#include <string>

namespace fg {

/// Slack added to a heading tolerance before comparing: a spread or distance computed
/// from headings that sit exactly at the tolerance must not fail it by a rounding error.
inline constexpr double kHeadingEpsilon = 1e-9;

/// Width of the arc, centred on the first heading, that holds every heading (degrees).
/// Never smaller than the true smallest arc, and equal to it whenever that arc is under
/// 180 degrees, so "spread <= tolerance" is exact for any sane tolerance. 0 when empty.
double circular_spread_deg(const std::deque<double>& headings);

/// The smaller angle between two headings, in [0, 180] degrees (359.9 and 0.1: 0.2).
double circular_distance_deg(double a, double b);

/// "123.40": a heading for log lines and reasons.
std::string format_deg(double deg);

}  // namespace fg
