// fastjxl vs libjxl 0.7 effort 1 and 2 on the simulator's own 5 MP frames (2464x2056, the
// tower cameras' sensor), Mono8 and RGB8, one thread, the daemon's encoder code
// (JxlFrameEncoder). Per frame: time (the benchmark's own column), MP/s, bytes.
// Goals and results: docs/fast-lossless.md.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "bench/bench_seconds.hpp"
#include "io/jxl_encoder.hpp"
#include "sim/scene_renderer.hpp"

namespace fg {
namespace {

constexpr std::uint32_t kWidth = 2464;
constexpr std::uint32_t kHeight = 2056;

Frame scene_frame(PixelFormat format) {
    Frame f;
    f.camera = format == PixelFormat::Mono8 ? "NIR" : "RGB";
    f.format = format;
    f.width = kWidth;
    f.height = kHeight;
    f.rotate = Rotation::Ccw90;
    render_scene(SceneParams{}, 118.0, format, kWidth, kHeight, f.pixels.bytes());
    return f;
}

// Args: {0 Mono8 | 1 RGB8, 0 fast | 1 libjxl effort 1 | 2 libjxl effort 2}.
void BM_Encode(benchmark::State& state) {
    const Frame frame = scene_frame(state.range(0) == 0 ? PixelFormat::Mono8 : PixelFormat::RGB8);
    const auto mode = state.range(1);
    const JxlSettings settings{0.0, mode == 2 ? 2 : 1,
                               mode == 0 ? JxlEncoderKind::Fast : JxlEncoderKind::Libjxl};
    JxlFrameEncoder encoder;
    std::size_t bytes = 0;
    for (auto _ : state) {
        EncodeResult r = encoder.encode(frame, settings);
        if (!r.ok()) throw std::runtime_error(r.error);
        bytes = r.bytes.size();
        benchmark::DoNotOptimize(r.bytes.data());
    }
    state.SetLabel(std::string(state.range(0) == 0 ? "Mono8 " : "RGB8 ") + (mode == 0 ? "fast"
                                                                            : mode == 1
                                                                                ? "libjxl e1"
                                                                                : "libjxl e2"));
    state.counters["bytes"] = static_cast<double>(bytes);
    state.counters["MP/s"] =
        benchmark::Counter(static_cast<double>(std::uint64_t{kWidth} * kHeight) / 1e6 *
                               static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Encode)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->ArgNames({"rgb", "encoder"})
    ->Unit(benchmark::kMillisecond)
    ->MinWarmUpTime(fg::bench_seconds(0.3))
    ->MinTime(fg::bench_seconds(1.0));

}  // namespace
}  // namespace fg

BENCHMARK_MAIN();
