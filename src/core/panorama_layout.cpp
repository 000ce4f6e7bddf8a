#include "core/panorama_layout.hpp"

#include <algorithm>
#include <cmath>

namespace fg {

namespace {

// The angle from a to b around the circle, [0, 180].
double separation(double a, double b) {
    const double d = std::fmod(std::fabs(a - b), 360.0);
    return std::min(d, 360.0 - d);
}

std::uint32_t width_at(std::uint32_t shown_width, std::uint32_t shown_height, std::uint32_t rows) {
    const double w = std::round(double(shown_width) * rows / shown_height);
    return static_cast<std::uint32_t>(std::max(1.0, w));
}

std::uint32_t strip_width(double px_per_deg) {
    return static_cast<std::uint32_t>(std::max(1.0, std::round(360.0 * px_per_deg)));
}

}  // namespace

double panorama_spacing(const std::vector<double>& headings) {
    std::vector<double> sorted = headings;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    if (sorted.size() < 2) return 360.0;
    double smallest = 360.0 - sorted.back() + sorted.front();  // across 0 degrees
    for (std::size_t i = 1; i < sorted.size(); ++i)
        smallest = std::min(smallest, sorted[i] - sorted[i - 1]);
    return smallest;
}

TileSize panorama_tile_size(std::uint32_t shown_width, std::uint32_t shown_height,
                            std::uint32_t tile_height, const std::vector<double>& headings) {
    if (shown_width == 0 || shown_height == 0 || tile_height == 0 || headings.empty()) return {};
    const double spacing = panorama_spacing(headings);
    std::uint32_t rows = tile_height;
    std::uint32_t cols = width_at(shown_width, shown_height, rows);
    const std::uint32_t wide = strip_width(cols / spacing);
    if (wide > kMaxPanoramaWidth) {
        rows = std::max<std::uint32_t>(1, rows * kMaxPanoramaWidth / wide);
        cols = width_at(shown_width, shown_height, rows);
        while (rows > 1 && strip_width(cols / spacing) > kMaxPanoramaWidth)
            cols = width_at(shown_width, shown_height, --rows);
    }
    return {cols, rows};
}

PanoramaLayout panorama_layout(const std::vector<double>& headings, TileSize tile) {
    PanoramaLayout out;
    if (headings.empty() || tile.width == 0 || tile.height == 0) return out;
    out.px_per_deg = tile.width / panorama_spacing(headings);
    out.width = strip_width(out.px_per_deg);
    out.height = tile.height;
    const auto w = static_cast<long long>(out.width);
    for (double h : headings) {
        const long long x = std::llround(h * out.px_per_deg - tile.width / 2.0);
        out.left.push_back(static_cast<std::uint32_t>(((x % w) + w) % w));
    }
    return out;
}

std::optional<std::size_t> nearest_stop(const std::vector<double>& headings, double heading_deg) {
    if (headings.empty() || !std::isfinite(heading_deg)) return std::nullopt;
    std::size_t best = 0;
    for (std::size_t i = 1; i < headings.size(); ++i)
        if (separation(headings[i], heading_deg) < separation(headings[best], heading_deg))
            best = i;
    if (separation(headings[best], heading_deg) > panorama_spacing(headings) / 2.0)
        return std::nullopt;
    return best;
}

}  // namespace fg
