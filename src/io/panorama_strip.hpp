#pragma once
// The panorama's pixels (issue 14, docs/delivery.md "Panorama"): a saved frame -> its
// tile (as displayed, i.e. the stored rotation applied to the pixels, shrunk with
// OpenCV's INTER_AREA), and a lap's tiles -> one strip laid out by core/panorama_layout.
//
// Threads: free functions, no shared state (OpenCV runs single-threaded in the daemon,
// io/preview_encoder). Errors: they throw std::exception (OpenCV, allocation); the
// caller (io/panorama_maker) turns that into a counted failure.

#include <cstdint>
#include <map>
#include <vector>

#include "core/frame.hpp"
#include "core/panorama_layout.hpp"

namespace fg {

struct PanoramaTile {
    TileSize size;  ///< as displayed
    PixelFormat format = PixelFormat::Mono8;
    std::vector<std::uint8_t> pixels;  ///< rows top to bottom, tightly packed
    UnixMs unix_ms = 0;                ///< the saved image's name
};

/// `frame` turned as its stored rotation shows it and shrunk to `size`. Throws
/// std::invalid_argument for a frame without its complete pixels.
PanoramaTile make_panorama_tile(const Frame& frame, TileSize size);

/// The strip for `headings` with each tile (by plan stop) at its place; RGB8 when any tile
/// is, columns no tile covers black. A tile of another size than the first (the camera's
/// resolution changed) is resized to it. Rotation::None: the pixels are as displayed.
Frame compose_panorama(const std::vector<double>& headings,
                       const std::map<std::size_t, PanoramaTile>& tiles);

}  // namespace fg
