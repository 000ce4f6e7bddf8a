#pragma once
// Prediction and coding of the samples of one group (or of the whole image when it fits
// one group): the clamped-gradient predictor of JPEG XL modular mode (predictor 5,
// clamp(N + W - NW, min(N, W), max(N, W)) with the format's edge rules), residuals
// zig-zag packed, then coded per context with a lookup table of (code + extra bits).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fastjxl/bit_writer.hpp"

namespace fg::fastjxl {

/// Packed residuals are < 1024: samples are 8-bit (grey, Y) or 9-bit signed (Co, Cg).
constexpr std::size_t kMaxPacked = 1024;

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

/// Packed residuals of one row of `rect` (`prev` = the row above inside the rect, or null).
template <typename T>
void predict_row(const T* cur, const T* prev, std::size_t width, std::uint16_t* out);

/// Adds the packed residuals of every `row_step`-th row of `rect` to `counts`.
template <typename T>
void count_residuals(const Plane<T>& plane, const Rect& rect, std::size_t row_step,
                     std::array<std::uint32_t, kMaxPacked>& counts);

/// Writes the residuals of `rect` with `table` (entry = bits << 5 | nbits).
template <typename T>
void write_residuals(const Plane<T>& plane, const Rect& rect, const std::uint32_t* table,
                     BitWriter& out);

}  // namespace fg::fastjxl
