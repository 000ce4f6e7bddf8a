#pragma once
// What a simulated camera (io/camera/sim_camera) sees: the view of the
// simulated world at a heading. The sim library draws it (sim/scene_renderer);
// the app wires that renderer in (app/rendered_scene), so io does not depend
// on sim, and a test can stand a scene of its own on the other side.
//
// Threads: render() runs on each sim camera's worker thread, and one scene is
// shared by every camera: implementations must be safe to call concurrently.

#include <cstdint>
#include <vector>

#include "core/frame.hpp"

namespace fg {

class SimScene {
  public:
    virtual ~SimScene() = default;
    /// Largest width or height render() accepts (checked when a camera is built).
    virtual std::uint32_t max_side() const = 0;
    /// Fills `pixels` (resized to w*h*channels(fmt)) with the view centred on
    /// heading_deg. Throws std::invalid_argument naming a value it cannot draw.
    virtual void render(double heading_deg, PixelFormat fmt, std::uint32_t w, std::uint32_t h,
                        std::vector<std::uint8_t>& pixels) const = 0;
};

}  // namespace fg
