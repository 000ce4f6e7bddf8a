// What a kept frame's memory costs the camera side per frame, at the full sensor
// size (2464x2056), side by side: a new zero-filled buffer per frame (what the
// Aravis stream and the debayer got before core/pixel_pool) against a buffer from
// the camera's pool that the previous frame gave back (docs/performance.md,
// "Copies"). Each iteration also writes the frame once, as a camera fills it.
#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>
#include <vector>

#include "core/pixel_pool.hpp"
#include "io/malloc_tuning.hpp"

namespace {

constexpr std::size_t kPixels = std::size_t{2464} * 2056;

void fill_like_a_camera(std::uint8_t* p, std::size_t n) {
    std::memset(p, 0x5a, n);
    benchmark::DoNotOptimize(p);
    benchmark::ClobberMemory();
}

void fresh(benchmark::State& state, std::size_t bytes) {
    fg::tune_malloc_for_large_frames();  // as the daemon starts: freed frames stay in the heap
    for (auto _ : state) {
        fg::PixelBuffer frame{std::vector<std::uint8_t>(bytes)};
        fill_like_a_camera(frame.data(), frame.size());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void pooled(benchmark::State& state, std::size_t bytes) {
    fg::tune_malloc_for_large_frames();
    auto pool = std::make_shared<fg::PixelPool>(3);
    for (auto _ : state) {
        fg::PixelBuffer frame = pool->take(bytes);
        fill_like_a_camera(frame.data(), frame.size());
    }  // released at the end of each iteration, as the encoder does
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void BM_FreshBufferMono8(benchmark::State& s) {
    fresh(s, kPixels);
}
void BM_PooledBufferMono8(benchmark::State& s) {
    pooled(s, kPixels);
}
void BM_FreshBufferRgb8(benchmark::State& s) {
    fresh(s, 3 * kPixels);
}
void BM_PooledBufferRgb8(benchmark::State& s) {
    pooled(s, 3 * kPixels);
}

}  // namespace

BENCHMARK(BM_FreshBufferMono8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PooledBufferMono8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FreshBufferRgb8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PooledBufferRgb8)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
