#include "core/sweep_plan_travel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fg {
namespace {

constexpr double kArcEpsilon = 1e-9;

// Length of the reachable arc of a limited mount, degrees (0, 360].
double arc_span(const TravelSettings& t) {
    const double span = normalize_heading(t.limit_max_deg - t.limit_min_deg);
    return span == 0.0 ? 360.0 : span;
}

// Position along the reachable arc, 0 at limit_min (may exceed the span when outside it).
double arc_position(double heading, const TravelSettings& t) {
    return normalize_heading(heading - t.limit_min_deg);
}

// Outside the arc: the nearer end of it.
double clamped_position(double heading, const TravelSettings& t) {
    const double span = arc_span(t);
    const double p = arc_position(heading, t);
    if (p <= span + kArcEpsilon) return std::min(p, span);
    return (p - span) < (360.0 - p) ? span : 0.0;
}

std::string deg(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", d);
    return buf;
}

}  // namespace

std::optional<std::string> unreachable_reason(double heading_deg, const TravelSettings& t) {
    if (t.travel == Travel::Continuous) return std::nullopt;
    if (arc_position(heading_deg, t) <= arc_span(t) + kArcEpsilon) return std::nullopt;
    return "heading " + deg(heading_deg) + " deg is beyond the cable limit: allowed " +
           deg(t.limit_min_deg) + " clockwise to " + deg(t.limit_max_deg) + " deg";
}

double travel_delta(double from_deg, double to_deg, const TravelSettings& t) {
    if (t.travel == Travel::Continuous) {
        double d = normalize_heading(to_deg - from_deg);  // [0, 360)
        return d > 180.0 ? d - 360.0 : d;
    }
    return clamped_position(to_deg, t) - clamped_position(from_deg, t);
}

std::vector<double> route(double from_deg, double to_deg, const TravelSettings& t) {
    const double to = normalize_heading(to_deg);
    if (t.travel == Travel::Continuous) return {to};
    const double delta = travel_delta(from_deg, to, t);
    const int legs = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / kMaxLegDeg)));
    const double start = t.limit_min_deg + clamped_position(from_deg, t);
    std::vector<double> out;
    for (int i = 1; i < legs; ++i)
        out.push_back(normalize_heading(start + delta * i / legs));
    out.push_back(to);
    return out;
}

}  // namespace fg
