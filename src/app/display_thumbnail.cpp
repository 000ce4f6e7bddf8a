#include "app/display_thumbnail.hpp"

#include <algorithm>

namespace fg {

Thumbnail make_thumbnail(const Frame& frame, std::uint32_t max_side) {
    Thumbnail t;
    t.camera = frame.camera;
    t.unix_ms = frame.tag.unix_ms;
    const std::size_t ch = static_cast<std::size_t>(channels(frame.format));
    const std::size_t w = frame.width, h = frame.height;
    if (w == 0 || h == 0 || max_side == 0 || frame.pixels.size() < w * h * ch) return t;
    const std::size_t step = (std::max(w, h) + max_side - 1) / max_side;
    const std::size_t sw = (w + step - 1) / step, sh = (h + step - 1) / step;  // sampled size
    const bool ccw = frame.rotate == Rotation::Ccw90;
    t.width = static_cast<std::uint32_t>(ccw ? sh : sw);
    t.height = static_cast<std::uint32_t>(ccw ? sw : sh);
    t.bgr.resize(static_cast<std::size_t>(t.width) * t.height * 3);
    std::uint8_t* out = t.bgr.data();
    for (std::size_t y = 0; y < t.height; ++y) {
        for (std::size_t x = 0; x < t.width; ++x, out += 3) {
            // Ccw90: displayed (x, y) is sensor (w - 1 - y, x).
            const std::size_t sx = ccw ? (sw - 1 - y) * step : x * step;
            const std::size_t sy = ccw ? x * step : y * step;
            const std::uint8_t* p = frame.pixels.data() + (sy * w + sx) * ch;
            out[0] = p[ch == 3 ? 2 : 0];
            out[1] = p[ch == 3 ? 1 : 0];
            out[2] = p[0];
        }
    }
    return t;
}

}  // namespace fg
