#pragma once
// fastjxl: a fast lossless JPEG XL encoder for 8-bit grey and RGB frames (docs/fast-lossless.md).
//
// Writes a bare codestream (ISO/IEC 18181-1) that any conforming decoder reads back
// bit-exact: one modular frame in 256x256 groups, YCoCg RCT for RGB, the clamped-gradient
// predictor with one context per channel, and per-frame prefix codes built from a sample
// of the residuals. Pure: bytes in, bytes out; no I/O.
//
// Threads: an instance is not thread-safe (it keeps its scratch buffers between frames);
// use one per thread. EncoderOptions::threads > 1 spreads one frame's groups over that many
// short-lived threads.

#include <cstdint>
#include <string>
#include <vector>

#include "fastjxl/bit_writer.hpp"
#include "fastjxl/residual_coder.hpp"
#include "fastjxl/residual_entropy.hpp"

namespace fg::fastjxl {

struct ImageView {
    const std::uint8_t* pixels = nullptr;  ///< rows top to bottom, RGB interleaved, no padding
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    unsigned channels = 1;     ///< 1 (grey) or 3 (RGB)
    unsigned orientation = 1;  ///< Exif orientation 1..8 stored in the header (8 = 90 deg CCW)
};

struct EncoderOptions {
    unsigned threads = 1;  ///< threads for one frame's groups; 1 = the calling thread only
};

/// Why `image` cannot be encoded ("" when it can).
std::string validate_image(const ImageView& image, std::size_t pixel_bytes);

class FastLosslessEncoder {
  public:
    /// Replaces `out` with the codestream. Returns "" or an error naming what is wrong with
    /// the input; `pixel_bytes` is the size of the buffer behind image.pixels.
    std::string encode(const ImageView& image, std::size_t pixel_bytes,
                       const EncoderOptions& options, std::vector<std::uint8_t>& out);

  private:
    struct Frame;
    void count_all(const Frame& f, unsigned threads);
    void write_groups(const Frame& f, unsigned threads);
    Frame plan_frame(const ImageView& image);
    BitWriter lf_global(const Frame& f, const EntropyCode& code,
                        std::vector<std::uint32_t>& sections) const;
    void assemble(const ImageView& image, const Frame& f, const BitWriter& global,
                  const std::vector<std::uint32_t>& sections, std::vector<std::uint8_t>& out);

    std::vector<std::int16_t> ycocg_;    ///< three planes after the RCT (RGB only)
    std::vector<ContextCounts> counts_;  ///< residual counts, per worker and context
    ResidualTables tables_;              ///< this frame's codes as lookup tables
    std::vector<BitWriter> group_bits_;  ///< one per group (multi-group frames)
    BitWriter header_;
};

}  // namespace fg::fastjxl
