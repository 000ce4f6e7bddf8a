#pragma once
// The sim library's procedural landscape (sim/scene_renderer) as the SimScene
// the simulated cameras draw from: the wiring between io and sim.
//
// Threads: render() is const and keeps no state; any thread, concurrently.

#include <memory>

#include "core/config.hpp"
#include "io/camera/sim_scene.hpp"
#include "sim/scene_renderer.hpp"

namespace fg {

class RenderedScene final : public SimScene {
  public:
    /// Throws std::invalid_argument when fov_deg is outside (0, 360].
    explicit RenderedScene(SceneParams params);

    std::uint32_t max_side() const override { return kMaxSceneSide; }
    void render(double heading_deg, PixelFormat fmt, std::uint32_t w, std::uint32_t h,
                std::vector<std::uint8_t>& pixels) const override;
    const SceneParams& params() const { return params_; }

  private:
    SceneParams params_;
};

/// The scene [sim] describes (fov_deg, smoke_bearing_deg), for make_camera(); each view
/// drawn once when frame_cache_mb > 0 (io/camera/cached_sim_scene.hpp).
std::shared_ptr<const SimScene> make_rendered_scene(const Config::Sim& sim);

}  // namespace fg
