#pragma once
// The fixed parts of our codestreams: signature, SizeHeader, ImageMetadata, FrameHeader
// and TOC (ISO/IEC 18181-1 A.1-A.6, C.3-C.4), hand-written for the one shape we emit:
// 8-bit grey or sRGB, one lossless modular frame with 256x256 groups, no extra channels.

#include <cstdint>
#include <vector>

#include "fastjxl/bit_writer.hpp"

namespace fg::fastjxl {

/// Signature, SizeHeader and ImageMetadata, padded to a byte (the frame starts aligned).
/// `orientation` is the Exif value 1..8 (8 = rotate 90 degrees counter-clockwise).
void write_image_header(BitWriter& out, std::uint32_t width, std::uint32_t height,
                        unsigned channels, unsigned orientation);

/// The FrameHeader of a last, regular, modular frame without filters.
void write_frame_header(BitWriter& out);

/// The TOC: one byte size per section, unpermuted, byte-aligned before and after.
void write_toc(BitWriter& out, const std::vector<std::uint32_t>& section_bytes);

}  // namespace fg::fastjxl
