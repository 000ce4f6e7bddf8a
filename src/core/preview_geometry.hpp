#pragma once
// [delivery] mode = preview (docs/delivery.md): the size a saved frame is shrunk to.
// Pure: the encoder worker asks this, then resamples (io/preview_encoder).

#include <cstdint>

#include "core/frame.hpp"

namespace fg {

struct PreviewSize {
    std::uint32_t width = 0;  ///< sensor columns of the shrunk frame (before the rotation)
    std::uint32_t height = 0;
    bool operator==(const PreviewSize&) const = default;
};

/// The sensor-oriented size whose long side is `long_side` and whose aspect ratio is the
/// frame's (the short side rounded to the nearest pixel, at least 1). A frame whose long
/// side is already <= long_side keeps its size: a preview is never enlarged. A zero side
/// (or long_side 0) gives {0, 0}: nothing to make.
PreviewSize preview_size(std::uint32_t width, std::uint32_t height, std::uint32_t long_side);

/// The preview's size as displayed: swapped when the rotation turns it (as the saved file).
PreviewSize displayed(PreviewSize sensor, Rotation rotate);

}  // namespace fg
