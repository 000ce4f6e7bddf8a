#include "core/preview_geometry.hpp"

#include <algorithm>

namespace fg {

PreviewSize preview_size(std::uint32_t width, std::uint32_t height, std::uint32_t long_side) {
    if (width == 0 || height == 0 || long_side == 0) return {};
    const std::uint64_t longer = std::max(width, height), shorter = std::min(width, height);
    if (longer <= long_side) return {width, height};
    // Rounded to nearest in integers: the sizes are exact for every frame, no float drift.
    const auto scaled = static_cast<std::uint32_t>(
        std::max<std::uint64_t>(1, (shorter * long_side + longer / 2) / longer));
    return width >= height ? PreviewSize{long_side, scaled} : PreviewSize{scaled, long_side};
}

PreviewSize displayed(PreviewSize sensor, Rotation rotate) {
    if (rotate == Rotation::Ccw90) return {sensor.height, sensor.width};
    return sensor;
}

}  // namespace fg
