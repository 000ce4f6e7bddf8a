// Rendering cost of one simulated frame at the full sensor size (2464x2056):
// the sim cameras must stay well under 0.3 s per kept frame on one core.
#include <benchmark/benchmark.h>

#include <vector>

#include "sim/scene_renderer.hpp"

namespace {

void render(benchmark::State& state, fg::PixelFormat fmt) {
    fg::SceneParams p;
    std::vector<std::uint8_t> out;
    double heading = p.smoke_bearing_deg;
    for (auto _ : state) {
        fg::render_scene(p, heading, fmt, 2464, 2056, out);
        benchmark::DoNotOptimize(out.data());
        heading += 0.5;  // a new view each time, like a sweeping gimbal
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_RenderRgb8(benchmark::State& s) {
    render(s, fg::PixelFormat::RGB8);
}
void BM_RenderMono8(benchmark::State& s) {
    render(s, fg::PixelFormat::Mono8);
}

}  // namespace

BENCHMARK(BM_RenderRgb8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderMono8)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
