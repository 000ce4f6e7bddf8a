#include "io/camera/camera_factory.hpp"

#include "io/camera/sim_camera.hpp"

namespace fg {

std::unique_ptr<Camera> make_camera(const CameraConfig& camera, CameraBackend backend,
                                    const Config::Sim& sim,
                                    std::function<double()> heading_source) {
    switch (backend) {
        case CameraBackend::Sim: {
            SimCameraSettings s;
            s.name = camera.name;
            s.format = camera.pixel_format;
            s.width = camera.width;
            s.height = camera.height;
            s.rotate = camera.rotate;
            s.scene.fov_deg = sim.fov_deg;
            s.scene.smoke_bearing_deg = sim.smoke_bearing_deg;
            return std::make_unique<SimCamera>(s, std::move(heading_source));
        }
        case CameraBackend::Aravis:
            throw ConfigError("[camera." + camera.name +
                              "] backend = aravis: this build has no Aravis backend yet; "
                              "allowed: sim");
    }
    throw ConfigError("[camera." + camera.name + "] backend: unknown");
}

}  // namespace fg
