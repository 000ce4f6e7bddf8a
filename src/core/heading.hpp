#pragma once
// Compass headings in degrees, the one normalisation every layer uses (the
// capture cycle, sweep plans, travel routes, the simulator and its scene).

#include <cmath>

namespace fg {

/// Any finite angle to [0, 360); never -0, never 360 (fmod of a tiny negative
/// plus 360 rounds up to 360, which is north again).
inline double normalize_heading(double deg) {
    double h = std::fmod(deg, 360.0);
    if (h < 0.0) h += 360.0;
    if (h >= 360.0) h = 0.0;
    return h + 0.0;  // -0 + 0 is +0
}

}  // namespace fg
