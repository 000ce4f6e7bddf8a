#pragma once
// Prediction and coding of the samples of one group (or of the whole image when it fits
// one group): the clamped-gradient predictor of JPEG XL modular mode (predictor 5,
// clamp(N + W - NW, min(N, W), max(N, W)) with the format's edge rules), residuals
// zig-zag packed, runs of zero residuals sent as LZ77 copies at distance 1 (a literal 0,
// then "repeat the last value n times"), everything else through a lookup table of
// (prefix code + extra bits).

#include <array>
#include <cstddef>
#include <cstdint>

#include "fastjxl/bit_writer.hpp"

namespace fg::fastjxl {

/// Packed residuals are < 1024: samples are 8-bit (grey, Y) or 9-bit signed (Co, Cg).
constexpr std::size_t kMaxPacked = 1024;
/// LZ77 parameters we signal: lengths are tokens from 224 on, copies at least 7 long.
constexpr std::uint32_t kLz77MinSymbol = 224;
constexpr std::uint32_t kLz77MinLength = 7;
/// Hybrid-uint 4-0-0 tokens of copy lengths up to a whole group channel (65536).
constexpr std::size_t kLengthTokens = 28;

/// One channel of the modular image; T is std::uint8_t (grey) or std::int16_t (YCoCg).
template <typename T>
struct Plane {
    const T* data = nullptr;
    std::size_t stride = 0;  ///< in samples
    const T* row(std::size_t y) const { return data + y * stride; }
};

/// A rectangle of the image, in pixels.
struct Rect {
    std::size_t x0 = 0;
    std::size_t y0 = 0;
    std::size_t width = 0;
    std::size_t height = 0;
};

/// What one context sent: packed residual values and LZ77 length tokens.
struct ContextCounts {
    std::array<std::uint32_t, kMaxPacked> literals{};
    std::array<std::uint32_t, kLengthTokens> lengths{};
};

/// How one context is written; entries are bits << 5 | nbits.
struct ContextTables {
    const std::uint32_t* literals = nullptr;  ///< per packed residual: code and extra bits
    const std::uint32_t* lengths = nullptr;   ///< per length token: the code only
    std::uint32_t distance = 0;               ///< the distance symbol (1 = the last value)
};

/// Hybrid-uint 4-0-0 of an LZ77 copy length minus kLz77MinLength.
struct LengthToken {
    std::uint32_t token;
    std::uint32_t nbits;
    std::uint32_t bits;
};
LengthToken length_token(std::uint32_t value);

/// Whether predict_row may use AVX2 when the CPU has it (default true). Not thread-safe:
/// set it before encoding; tests use it to check the baseline path on its own.
void allow_simd(bool allowed);
/// Whether predict_row uses AVX2 now (allowed and supported by this CPU).
bool simd_in_use();

/// Packed residuals of one row of a rect (`prev` = the row above inside the rect, or null).
template <typename T>
void predict_row(const T* cur, const T* prev, std::size_t width, std::uint16_t* out);

/// Adds every `row_step`-th row of `rect` to `counts` (runs then end with their row).
template <typename T>
void count_residuals(const Plane<T>& plane, const Rect& rect, std::size_t row_step,
                     ContextCounts& counts);

/// Writes all residuals of `rect`, one channel of a group, with `tables`.
template <typename T>
void write_residuals(const Plane<T>& plane, const Rect& rect, const ContextTables& tables,
                     BitWriter& out);

}  // namespace fg::fastjxl
