#pragma once
// Bayer 8-bit mosaic -> packed RGB8, bilinear. Pure: no Aravis, no I/O.
// Cameras that send BayerRG8/GR8/GB8/BG8 are converted on the camera thread
// before the frame is queued, so the encoder only ever sees Mono8 or RGB8.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace fg {

/// The colour of the top-left 2x2 cell, row by row: RG = R G / G B.
enum class BayerPattern { RG, GR, GB, BG };

/// BayerRG8 -> RG, ...; nullopt for anything that is not an 8-bit Bayer name.
std::optional<BayerPattern> bayer_pattern(std::string_view genicam_name);

/// Demosaics `src` (width x height, one byte per pixel) into `rgb` (resized to
/// width * height * 3). Borders mirror the mosaic. width and height >= 2.
void debayer_bilinear(const std::uint8_t* src, std::uint32_t width, std::uint32_t height,
                      BayerPattern pattern, std::vector<std::uint8_t>& rgb);

}  // namespace fg
