#include "core/frame.hpp"

#include <cmath>

namespace fg {

int heading_decidegrees(double heading_deg) {
    long d = std::lround(heading_deg * 10.0) % 3600;
    if (d < 0) d += 3600;
    return static_cast<int>(d);
}

}  // namespace fg
