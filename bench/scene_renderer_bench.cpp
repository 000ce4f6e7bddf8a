// Rendering cost of one simulated frame at the full sensor size (2464x2056):
// the sim cameras must stay well under 0.3 s per kept frame on one core. And the
// cost of a view the daemon's CachedSimScene already holds (a gimbal at rest): one
// copy, the issue 12 goal of a simulator that costs nothing per frame.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "io/camera/cached_sim_scene.hpp"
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

// The procedural scene behind the SimScene interface, as app/rendered_scene wires it.
class ProceduralScene final : public fg::SimScene {
  public:
    std::uint32_t max_side() const override { return fg::kMaxSceneSide; }
    void render(double heading_deg, fg::PixelFormat fmt, std::uint32_t w, std::uint32_t h,
                std::vector<std::uint8_t>& pixels) const override {
        fg::render_scene(fg::SceneParams{}, heading_deg, fmt, w, h, pixels);
    }
};

void cached(benchmark::State& state, fg::PixelFormat fmt) {
    fg::CachedSimScene scene(std::make_shared<ProceduralScene>(), 256u << 20);
    std::vector<std::uint8_t> out;
    for (auto _ : state) {
        scene.render(30.0, fmt, 2464, 2056, out);  // the first two draw it, then copies
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_CachedViewRgb8(benchmark::State& s) {
    cached(s, fg::PixelFormat::RGB8);
}
void BM_CachedViewMono8(benchmark::State& s) {
    cached(s, fg::PixelFormat::Mono8);
}

}  // namespace

BENCHMARK(BM_CachedViewRgb8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CachedViewMono8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderRgb8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderMono8)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
