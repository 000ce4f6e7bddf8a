#include "fastjxl/residual_coder.hpp"

#include <algorithm>

namespace fg::fastjxl {
namespace {

constexpr std::size_t kChunk = 16;
// A run is sent as two literal zeros and a copy of the rest at distance 1. Two, so that
// the copy is zeros even for a decoder that counts distances from 2 (a stream without the
// special-distance table); one bit or two per run.
constexpr std::size_t kRunLiterals = 2;
constexpr std::size_t kMinRun = kRunLiterals + kLz77MinLength;

inline std::uint16_t pack_signed(int r) {
    return static_cast<std::uint16_t>(r >= 0 ? 2 * r : -2 * r - 1);
}

// Leading zero residuals of a chunk of n <= 16 (n when all are zero).
inline std::size_t zero_prefix(const std::uint16_t* res, std::size_t n) {
    unsigned mask = 0;
    for (std::size_t i = 0; i < kChunk; ++i)
        mask |= (res[i] == 0 ? 1U : 0U) << i;
    const auto prefix = static_cast<std::size_t>(__builtin_ctz(~mask));  // bit 16 stays clear
    return std::min(prefix, n);
}

// Turns a channel's rows into literals and zero runs; a Sink counts or writes them. Runs
// start only at chunk starts (whole zero chunks), as the check is one compare per chunk.
template <typename Sink>
class RunCoder {
  public:
    explicit RunCoder(Sink& sink) : sink_(sink) {}

    void row(const std::uint16_t* res, std::size_t width) {
        for (std::size_t x = 0; x < width; x += kChunk) {
            const std::size_t n = std::min(kChunk, width - x);
            const std::size_t prefix = zero_prefix(res + x, n);
            if (prefix == n) {
                run_ += n;
                continue;
            }
            flush_plus(prefix);
            sink_.literals(res + x + prefix, n - prefix);
        }
    }
    void finish() { flush_plus(0); }

  private:
    void flush_plus(std::size_t extra) {
        std::size_t run = run_ + extra;
        run_ = 0;
        if (run >= kMinRun) {
            sink_.run(static_cast<std::uint32_t>(run - kMinRun));
            return;
        }
        static constexpr std::uint16_t kZeros[kMinRun] = {};
        sink_.literals(kZeros, run);
    }

    Sink& sink_;
    std::size_t run_ = 0;
};

struct CountSink {
    ContextCounts& counts;
    void literals(const std::uint16_t* v, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i)
            ++counts.literals[v[i]];
    }
    void run(std::uint32_t length_value) {
        counts.literals[0] += kRunLiterals;
        ++counts.lengths[length_token(length_value).token];
    }
};

// Writes through a BitCursor held by value (BitWriter::cursor()): the sink lives in
// write_residuals' frame, so its state stays in registers across the row.
struct WriteSink {
    const std::uint32_t* literal_codes;
    const std::uint32_t* length_codes;
    std::uint32_t distance;
    BitCursor bits;

    // Code and extra bits of samples i and i+1 (at most 2 x 24 bits), as one piece.
    std::uint64_t pair(const std::uint16_t* v, std::size_t i, unsigned& nbits) const {
        const std::uint32_t a = literal_codes[v[i]];
        const std::uint32_t b = literal_codes[v[i + 1]];
        const unsigned na = a & 31U;
        nbits = na + (b & 31U);
        return (std::uint64_t{a} >> 5) | ((std::uint64_t{b} >> 5) << na);
    }
    void literals(const std::uint16_t* v, std::size_t n) {
        // Four samples per put when they fit in 56 bits (nearly always): the puts form one
        // dependency chain through the pending-bit count, so fewer puts is the speed.
        std::size_t i = 0;
        for (; i + 3 < n; i += 4) {
            unsigned n1 = 0, n2 = 0;
            const std::uint64_t p1 = pair(v, i, n1);
            const std::uint64_t p2 = pair(v, i + 2, n2);
            if (n1 + n2 <= 56) {
                bits.put(n1 + n2, p1 | (p2 << n1));
            } else {
                bits.put(n1, p1);
                bits.put(n2, p2);
            }
        }
        for (; i + 1 < n; i += 2) {
            unsigned n1 = 0;
            const std::uint64_t p1 = pair(v, i, n1);
            bits.put(n1, p1);
        }
        if (i < n) {
            const std::uint32_t e = literal_codes[v[i]];
            bits.put(e & 31U, e >> 5);
        }
    }
    void run(std::uint32_t length_value) {
        const std::uint32_t zero = literal_codes[0];
        for (std::size_t i = 0; i < kRunLiterals; ++i)
            bits.put(zero & 31U, zero >> 5);
        const LengthToken t = length_token(length_value);
        const std::uint32_t e = length_codes[t.token];
        bits.put(e & 31U, e >> 5);
        bits.put(t.nbits, t.bits);
        bits.put(distance & 31U, distance >> 5);
    }
};

}  // namespace

LengthToken length_token(std::uint32_t value) {
    if (value < 16) return {value, 0, 0};
    const auto n = static_cast<std::uint32_t>(31 - __builtin_clz(value));
    return {16 + n - 4, n, value - (1U << n)};
}

namespace {

// The predictor body, in 16-bit lanes (samples are 9-bit at most, N + W - NW 11-bit), so
// the compiler vectorises the loop; compiled twice below, for AVX2 and for baseline x86-64.
template <typename T>
__attribute__((always_inline)) inline void predict_row_body(const T* cur, const T* prev,
                                                            std::size_t width, std::uint16_t* out) {
    if (prev == nullptr) {
        // First row: N = NW = W, so the prediction is W (0 for the very first sample).
        out[0] = pack_signed(cur[0]);
        for (std::size_t x = 1; x < width; ++x) {
            const auto r = static_cast<std::int16_t>(cur[x] - cur[x - 1]);
            out[x] = static_cast<std::uint16_t>((r * 2) ^ (r >> 15));
        }
        return;
    }
    // First column: W = NW = N, so the prediction is N.
    out[0] = pack_signed(cur[0] - prev[0]);
    for (std::size_t x = 1; x < width; ++x) {
        const auto n = static_cast<std::int16_t>(prev[x]);
        const auto w = static_cast<std::int16_t>(cur[x - 1]);
        const auto nw = static_cast<std::int16_t>(prev[x - 1]);
        const auto grad = static_cast<std::int16_t>(n + w - nw);
        const std::int16_t lo = std::min(n, w);
        const std::int16_t hi = std::max(n, w);
        const std::int16_t pred = std::min(std::max(grad, lo), hi);
        const auto r = static_cast<std::int16_t>(cur[x] - pred);
        out[x] = static_cast<std::uint16_t>((r * 2) ^ (r >> 15));
    }
}

template <typename T>
void predict_row_baseline(const T* cur, const T* prev, std::size_t width, std::uint16_t* out) {
    predict_row_body(cur, prev, width, out);
}

#if defined(__x86_64__)
template <typename T>
__attribute__((target("avx2"))) void predict_row_avx2(const T* cur, const T* prev,
                                                      std::size_t width, std::uint16_t* out) {
    predict_row_body(cur, prev, width, out);
}
#endif

bool g_simd_allowed = true;

}  // namespace

void allow_simd(bool allowed) {
    g_simd_allowed = allowed;
}

bool simd_in_use() {
#if defined(__x86_64__)
    static const bool have_avx2 = __builtin_cpu_supports("avx2") != 0;
    return g_simd_allowed && have_avx2;
#else
    return false;
#endif
}

template <typename T>
void predict_row(const T* cur, const T* prev, std::size_t width, std::uint16_t* out) {
#if defined(__x86_64__)
    if (simd_in_use()) {
        predict_row_avx2(cur, prev, width, out);
        return;
    }
#endif
    predict_row_baseline(cur, prev, width, out);
}

template <typename T>
void count_residuals(const Plane<T>& plane, const Rect& rect, std::size_t row_step,
                     ContextCounts& counts) {
    alignas(32) std::array<std::uint16_t, 256 + kChunk> res{};
    CountSink sink{counts};
    for (std::size_t y = 0; y < rect.height; y += row_step) {
        const T* cur = plane.row(rect.y0 + y) + rect.x0;
        const T* prev = y == 0 ? nullptr : plane.row(rect.y0 + y - 1) + rect.x0;
        predict_row(cur, prev, rect.width, res.data());
        RunCoder<CountSink> runs(sink);
        runs.row(res.data(), rect.width);
        runs.finish();
    }
}

template <typename T>
void write_residuals(const Plane<T>& plane, const Rect& rect, const ContextTables& tables,
                     BitWriter& out) {
    alignas(32) std::array<std::uint16_t, 256 + kChunk> res{};
    WriteSink sink{tables.literals, tables.lengths, tables.distance, {}};
    RunCoder<WriteSink> runs(sink);
    for (std::size_t y = 0; y < rect.height; ++y) {
        const T* cur = plane.row(rect.y0 + y) + rect.x0;
        const T* prev = y == 0 ? nullptr : plane.row(rect.y0 + y - 1) + rect.x0;
        predict_row(cur, prev, rect.width, res.data());
        out.reserve(rect.width * 3 + 16);  // at most 15 code + 9 extra bits per sample
        sink.bits = out.cursor();
        runs.row(res.data(), rect.width);
        runs.finish();
        out.commit(sink.bits);
    }
}

template void predict_row(const std::uint8_t*, const std::uint8_t*, std::size_t, std::uint16_t*);
template void predict_row(const std::int16_t*, const std::int16_t*, std::size_t, std::uint16_t*);
template void count_residuals(const Plane<std::uint8_t>&, const Rect&, std::size_t, ContextCounts&);
template void count_residuals(const Plane<std::int16_t>&, const Rect&, std::size_t, ContextCounts&);
template void write_residuals(const Plane<std::uint8_t>&, const Rect&, const ContextTables&,
                              BitWriter&);
template void write_residuals(const Plane<std::int16_t>&, const Rect&, const ContextTables&,
                              BitWriter&);

}  // namespace fg::fastjxl
