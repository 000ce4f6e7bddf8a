#pragma once
// The one place that picks a camera backend from the configuration.

#include <functional>
#include <memory>

#include "core/config.hpp"
#include "io/camera/camera.hpp"
#include "io/camera/sim_camera_power.hpp"
#include "io/camera/sim_scene.hpp"

namespace fg {

/// `backend` is the resolved backend (the section's, or the --sim default).
/// `scene` is what simulated cameras see (the app passes the sim library's,
/// app/rendered_scene); `heading_source` gives them the gimbal's current heading
/// (called on a camera thread: it must be thread-safe). Throws ConfigError
/// when the backend is not available in this build. `power`: the sim cameras' switches
/// (`camera NAME off|on`, the in-process simulator's); null: always on.
std::unique_ptr<Camera> make_camera(const CameraConfig& camera, CameraBackend backend,
                                    std::shared_ptr<const SimScene> scene,
                                    std::function<double()> heading_source,
                                    std::shared_ptr<const SimCameraPower> power = nullptr);

}  // namespace fg
