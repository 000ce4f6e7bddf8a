#pragma once
// Which way the gimbal turns between two headings (DESIGN.md 2.3 `kd<h>`).
//
// Continuous mount: always the short way round (350 -> 10 is +20 through 0).
// Limited mount (a cable stop): the way that stays inside the reachable arc, even
// when that is the long way (350 -> 10 with the stop at 0 is -340). A controller
// that always takes the short way follows a limited route because route() splits it
// into legs of at most kMaxLegDeg, each of which is its own short way.
//
// Pure functions; no state.

#include <optional>
#include <string>
#include <vector>

#include "core/heading.hpp"  // normalize_heading, used by every caller of route()
#include "core/sweep_plan_types.hpp"

namespace fg {

/// Longest leg of a route: well under 180 so the short way of each leg is unambiguous.
inline constexpr double kMaxLegDeg = 170.0;

/// Why `heading_deg` cannot be reached on this mount ("heading 5.00 deg is beyond the
/// cable limit: allowed [20.00, 340.00] clockwise"), or nullopt when it can.
std::optional<std::string> unreachable_reason(double heading_deg, const TravelSettings& t);

/// The signed rotation (degrees, + = clockwise/increasing) a move from `from` to `to`
/// makes on this mount. A `from` outside a limited arc counts from the nearer limit.
double travel_delta(double from_deg, double to_deg, const TravelSettings& t);

/// The kd targets to send in order to go from `from` to `to` on this mount: just {to}
/// on a continuous mount, and on a limited one enough intermediate headings that no
/// leg is longer than kMaxLegDeg. The last element is `to`, normalised.
std::vector<double> route(double from_deg, double to_deg, const TravelSettings& t);

}  // namespace fg
