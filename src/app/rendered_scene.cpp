#include "app/rendered_scene.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "io/camera/cached_sim_scene.hpp"

namespace fg {

namespace {

SceneParams checked(SceneParams p) {
    if (!(p.fov_deg > 0 && p.fov_deg <= 360))
        throw std::invalid_argument("sim scene: fov_deg = " + std::to_string(p.fov_deg) +
                                    ", allowed (0, 360]");
    return p;
}

}  // namespace

RenderedScene::RenderedScene(SceneParams params) : params_(checked(std::move(params))) {}

void RenderedScene::render(double heading_deg, PixelFormat fmt, std::uint32_t w, std::uint32_t h,
                           std::vector<std::uint8_t>& pixels) const {
    render_scene(params_, heading_deg, fmt, w, h, pixels);
}

std::shared_ptr<const SimScene> make_rendered_scene(const Config::Sim& sim) {
    SceneParams p;
    p.fov_deg = sim.fov_deg;
    p.smoke_bearing_deg = sim.smoke_bearing_deg;
    auto scene = std::make_shared<RenderedScene>(p);
    if (sim.frame_cache_mb == 0) return scene;
    return std::make_shared<CachedSimScene>(
        scene, static_cast<std::size_t>(sim.frame_cache_mb) * 1024 * 1024);
}

}  // namespace fg
