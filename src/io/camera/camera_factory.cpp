#include "io/camera/camera_factory.hpp"

#include "io/camera/aravis_camera.hpp"
#include "io/camera/sim_camera.hpp"

namespace fg {

std::unique_ptr<Camera> make_camera(const CameraConfig& camera, CameraBackend backend,
                                    std::shared_ptr<const SimScene> scene,
                                    std::function<double()> heading_source,
                                    std::shared_ptr<const SimCameraPower> power) {
    switch (backend) {
        case CameraBackend::Sim: {
            SimCameraSettings s{.name = camera.name,
                                .format = camera.pixel_format,
                                .width = camera.width,
                                .height = camera.height,
                                .rotate = camera.rotate,
                                .scene = std::move(scene),
                                .power = std::move(power)};
            return std::make_unique<SimCamera>(std::move(s), std::move(heading_source));
        }
        case CameraBackend::Aravis:  // device_id and discovery: core/config_check
            return std::make_unique<AravisCamera>(camera);
    }
    throw ConfigError("[camera." + camera.name + "] backend: unknown");
}

}  // namespace fg
