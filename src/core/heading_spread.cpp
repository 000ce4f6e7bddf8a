#include "core/heading_spread.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fg {
namespace {

// Offset from `from` to `to` around the circle, in (-180, 180].
double signed_offset_deg(double from, double to) {
    double d = std::fmod(to - from, 360.0);
    if (d > 180.0) d -= 360.0;
    if (d <= -180.0) d += 360.0;
    return d;
}

}  // namespace

double circular_spread_deg(const std::deque<double>& headings) {
    double lo = 0.0;
    double hi = 0.0;
    for (double h : headings) {
        const double d = signed_offset_deg(headings.front(), h);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    return hi - lo;
}

double circular_distance_deg(double a, double b) {
    return std::abs(signed_offset_deg(a, b));
}

std::string format_deg(double deg) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", deg);
    return buf;
}

}  // namespace fg
