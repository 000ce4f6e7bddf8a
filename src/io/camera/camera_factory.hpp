#pragma once
// The one place that picks a camera backend from the configuration.

#include <functional>
#include <memory>

#include "core/config.hpp"
#include "io/camera/camera.hpp"

namespace fg {

/// `backend` is the resolved backend (the section's, or the --sim default).
/// `heading_source` gives the gimbal's current heading to simulated cameras
/// (called on a camera thread: it must be thread-safe). Throws ConfigError
/// when the backend is not available in this build.
std::unique_ptr<Camera> make_camera(const CameraConfig& camera, CameraBackend backend,
                                    const Config::Sim& sim, std::function<double()> heading_source);

}  // namespace fg
