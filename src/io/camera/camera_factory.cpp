#include "io/camera/camera_factory.hpp"

#include <arpa/inet.h>

#include "io/camera/aravis_camera.hpp"
#include "io/camera/sim_camera.hpp"

namespace fg {

namespace {

// Opening by anything but an IPv4 address needs Aravis's device lookup, which
// broadcasts discovery on every interface: only when the operator asks.
void check_aravis(const CameraConfig& camera) {
    in_addr a{};
    if (camera.device_id.empty())
        throw ConfigError("[camera." + camera.name +
                          "] backend = aravis requires device_id (an IPv4 address, or an Aravis "
                          "device id / serial number with discovery = true)");
    if (inet_pton(AF_INET, camera.device_id.c_str(), &a) != 1 && !camera.discovery)
        throw ConfigError("[camera." + camera.name + "] device_id = '" + camera.device_id +
                          "' is not an IPv4 address; opening by Aravis id or serial number runs "
                          "network discovery: set discovery = true to allow it");
}

}  // namespace

std::unique_ptr<Camera> make_camera(const CameraConfig& camera, CameraBackend backend,
                                    std::shared_ptr<const SimScene> scene,
                                    std::function<double()> heading_source) {
    switch (backend) {
        case CameraBackend::Sim: {
            SimCameraSettings s{.name = camera.name,
                                .format = camera.pixel_format,
                                .width = camera.width,
                                .height = camera.height,
                                .rotate = camera.rotate,
                                .scene = std::move(scene)};
            return std::make_unique<SimCamera>(std::move(s), std::move(heading_source));
        }
        case CameraBackend::Aravis:
            check_aravis(camera);
            return std::make_unique<AravisCamera>(camera);
    }
    throw ConfigError("[camera." + camera.name + "] backend: unknown");
}

}  // namespace fg
