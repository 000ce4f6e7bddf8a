#pragma once
// --display: a frame shrunk for the window, as the saved file shows it.
// Pure: no clock, no window; cheap enough to run on an encoder worker
// (nearest-neighbour sampling, at most max_side x max_side pixels written).

#include <cstdint>
#include <string>
#include <vector>

#include "core/frame.hpp"

namespace fg {

struct Thumbnail {
    std::string camera;
    UnixMs unix_ms = 0;
    std::uint32_t width = 0;  ///< as displayed (after the frame's rotation)
    std::uint32_t height = 0;
    std::vector<std::uint8_t> bgr;  ///< rows top to bottom, B G R interleaved (OpenCV's order)
};

/// Every step-th pixel of the frame, step the smallest integer that keeps both sides
/// <= max_side, rotated like the stored file (Rotation::Ccw90 turns it 90° counter-
/// clockwise); Mono8 is repeated into the three channels. An empty frame (no pixels,
/// zero size or fewer pixels than width*height*channels) gives an empty thumbnail.
Thumbnail make_thumbnail(const Frame& frame, std::uint32_t max_side);

}  // namespace fg
