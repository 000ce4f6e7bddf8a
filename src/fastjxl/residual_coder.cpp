#include "fastjxl/residual_coder.hpp"

#include <algorithm>

namespace fg::fastjxl {
namespace {

inline std::uint16_t pack_signed(int r) {
    return static_cast<std::uint16_t>(r >= 0 ? 2 * r : -2 * r - 1);
}

}  // namespace

template <typename T>
void predict_row(const T* cur, const T* prev, std::size_t width, std::uint16_t* out) {
    if (prev == nullptr) {
        // First row: N = NW = W, so the prediction is W (0 for the very first sample).
        out[0] = pack_signed(cur[0]);
        for (std::size_t x = 1; x < width; ++x)
            out[x] = pack_signed(cur[x] - cur[x - 1]);
        return;
    }
    // First column: W = NW = N, so the prediction is N.
    out[0] = pack_signed(cur[0] - prev[0]);
    for (std::size_t x = 1; x < width; ++x) {
        const int n = prev[x];
        const int w = cur[x - 1];
        const int nw = prev[x - 1];
        const int lo = std::min(n, w);
        const int hi = std::max(n, w);
        const int grad = std::clamp(n + w - nw, lo, hi);
        out[x] = pack_signed(cur[x] - grad);
    }
}

template <typename T>
void count_residuals(const Plane<T>& plane, const Rect& rect, std::size_t row_step,
                     std::array<std::uint32_t, kMaxPacked>& counts) {
    std::array<std::uint16_t, 256> res{};
    for (std::size_t y = 0; y < rect.height; y += row_step) {
        const T* cur = plane.row(rect.y0 + y) + rect.x0;
        const T* prev = y == 0 ? nullptr : plane.row(rect.y0 + y - 1) + rect.x0;
        predict_row(cur, prev, rect.width, res.data());
        for (std::size_t x = 0; x < rect.width; ++x)
            ++counts[res[x]];
    }
}

template <typename T>
void write_residuals(const Plane<T>& plane, const Rect& rect, const std::uint32_t* table,
                     BitWriter& out) {
    std::array<std::uint16_t, 256> res{};
    for (std::size_t y = 0; y < rect.height; ++y) {
        const T* cur = plane.row(rect.y0 + y) + rect.x0;
        const T* prev = y == 0 ? nullptr : plane.row(rect.y0 + y - 1) + rect.x0;
        predict_row(cur, prev, rect.width, res.data());
        out.reserve(rect.width * 3);  // at most 15 code + 9 extra bits per sample
        for (std::size_t x = 0; x < rect.width; ++x) {
            const std::uint32_t e = table[res[x]];
            out.put(e & 31U, e >> 5);
        }
    }
}

template void predict_row(const std::uint8_t*, const std::uint8_t*, std::size_t, std::uint16_t*);
template void predict_row(const std::int16_t*, const std::int16_t*, std::size_t, std::uint16_t*);
template void count_residuals(const Plane<std::uint8_t>&, const Rect&, std::size_t,
                              std::array<std::uint32_t, kMaxPacked>&);
template void count_residuals(const Plane<std::int16_t>&, const Rect&, std::size_t,
                              std::array<std::uint32_t, kMaxPacked>&);
template void write_residuals(const Plane<std::uint8_t>&, const Rect&, const std::uint32_t*,
                              BitWriter&);
template void write_residuals(const Plane<std::int16_t>&, const Rect&, const std::uint32_t*,
                              BitWriter&);

}  // namespace fg::fastjxl
