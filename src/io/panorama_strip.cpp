#include "io/panorama_strip.hpp"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace fg {

namespace {

int cv_type(PixelFormat f) {
    return f == PixelFormat::Mono8 ? CV_8UC1 : CV_8UC3;
}

// A view of a tile's pixels (not a copy).
cv::Mat tile_view(const PanoramaTile& t) {
    return cv::Mat(static_cast<int>(t.size.height), static_cast<int>(t.size.width),
                   cv_type(t.format), const_cast<std::uint8_t*>(t.pixels.data()));
}

// `tile` as `size` and `format`: the strip's.
cv::Mat fitted(const PanoramaTile& tile, TileSize size, PixelFormat format) {
    cv::Mat m = tile_view(tile);
    if (tile.size != size) {
        cv::Mat r;
        cv::resize(m, r, cv::Size(int(size.width), int(size.height)), 0, 0, cv::INTER_AREA);
        m = r;
    }
    if (tile.format != format) {
        cv::Mat c;
        cv::cvtColor(m, c, cv::COLOR_GRAY2RGB);
        m = c;
    }
    return m;
}

}  // namespace

PanoramaTile make_panorama_tile(const Frame& frame, TileSize size) {
    const std::size_t need = static_cast<std::size_t>(frame.width) * frame.height *
                             static_cast<std::size_t>(channels(frame.format));
    if (frame.width == 0 || frame.height == 0 || frame.pixels.size() < need || size.width == 0)
        throw std::invalid_argument("frame " + std::to_string(frame.width) + "x" +
                                    std::to_string(frame.height) +
                                    " has no complete pixels to shrink");
    const cv::Mat src(static_cast<int>(frame.height), static_cast<int>(frame.width),
                      cv_type(frame.format), const_cast<std::uint8_t*>(frame.pixels.data()));
    PanoramaTile tile;
    tile.size = size;
    tile.format = frame.format;
    tile.unix_ms = frame.tag.unix_ms;
    tile.pixels.resize(static_cast<std::size_t>(size.width) * size.height *
                       static_cast<std::size_t>(channels(frame.format)));
    cv::Mat dst = tile_view(tile);  // writes into tile.pixels
    if (frame.rotate == Rotation::Ccw90) {
        // Shrink in sensor orientation (fewer pixels to turn), then turn as the JPEG XL
        // orientation the saved file carries (JXL_ORIENT_ROTATE_90_CCW) shows it.
        cv::Mat small;
        cv::resize(src, small, cv::Size(int(size.height), int(size.width)), 0, 0, cv::INTER_AREA);
        cv::rotate(small, dst, cv::ROTATE_90_COUNTERCLOCKWISE);
    } else {
        cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
    }
    return tile;
}

Frame compose_panorama(const std::vector<double>& headings,
                       const std::map<std::size_t, PanoramaTile>& tiles) {
    if (tiles.empty()) throw std::invalid_argument("no tiles to compose");
    const TileSize size = tiles.begin()->second.size;
    const PanoramaLayout layout = panorama_layout(headings, size);
    const bool rgb = std::any_of(tiles.begin(), tiles.end(), [](const auto& t) {
        return t.second.format == PixelFormat::RGB8;
    });
    Frame out;
    out.format = rgb ? PixelFormat::RGB8 : PixelFormat::Mono8;
    out.width = layout.width;
    out.height = layout.height;
    out.rotate = Rotation::None;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(out.width) * out.height *
                                    static_cast<std::size_t>(channels(out.format)));  // black
    cv::Mat strip(int(out.height), int(out.width), cv_type(out.format), bytes.data());
    for (const auto& [stop, tile] : tiles) {
        if (stop >= layout.left.size()) continue;
        const cv::Mat m = fitted(tile, size, out.format);
        const int left = int(layout.left[stop]);
        const int first = std::min(m.cols, strip.cols - left);  // up to the right edge
        m.colRange(0, first).copyTo(strip.colRange(left, left + first));
        if (first < m.cols)  // the rest wraps across 0 degrees
            m.colRange(first, m.cols).copyTo(strip.colRange(0, m.cols - first));
        out.tag.unix_ms = std::max(out.tag.unix_ms, tile.unix_ms);
    }
    out.pixels = PixelBuffer(std::move(bytes));
    return out;
}

}  // namespace fg
