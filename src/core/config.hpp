#pragma once
// The whole configuration as one struct. Each field names its key, unit,
// range and default; docs/configuration.md is the operator's copy of this.
// Precedence: defaults < config file < --set SECTION.KEY=VALUE.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/frame.hpp"

namespace fg {

enum class CameraBackend { Sim, Aravis };

struct CameraConfig {
    std::string name;                      ///< from [camera.NAME]: RGB, ACR, NIR, ...
    std::optional<CameraBackend> backend;  ///< backend = sim|aravis; unset: sim under --sim
    std::string device_id;                 ///< device_id: address or Aravis id (aravis)
    PixelFormat pixel_format = PixelFormat::Mono8;  ///< pixel_format = Mono8|RGB8; RGB camera: RGB8
    Rotation rotate = Rotation::Ccw90;              ///< rotate = ccw90|none
    std::uint32_t width = 1280;                     ///< width, px [16, 8192], 1280
    std::uint32_t height = 1024;                    ///< height, px [16, 8192], 1024
};

struct Config {
    struct Tower {
        std::string name = "T01";  ///< [tower] name: [A-Za-z0-9_-]{1,32}, topic segment
    } tower;

    struct Serial {
        std::string device = "/dev/ttyACM0";  ///< [serial] device: path
        std::uint32_t baud = 115200;          ///< [serial] baud: 9600..921600 (standard rates)
        double reopen_max_s = 10.0;           ///< [serial] reopen_max_s: backoff cap, s [0.1, 600]
    } serial;

    struct Motion {
        int stationary_is_moving = 1;  ///< [motion] stationary_is_moving: is_moving value meaning still, 0|1
        double heading_tolerance_deg = 0.2;  ///< [motion] heading_tolerance_deg: [0, 10], 0.2
        int stable_samples = 3;              ///< [motion] stable_samples: [1, 1000], 3
        int stop_delay_ms = 100;             ///< [motion] stop_delay_ms: [100, 60000], 100
        double stop_timeout_s = 30.0;        ///< [motion] stop_timeout_s: [0.5, 3600], 30
    } motion;

    struct Capture {
        double interval_s = 10.0;      ///< [capture] interval_s: [0, 86400], 10; 0 = back to back
        int settle_frames = 3;         ///< [capture] settle_frames: [0, 100], 3
        int trigger_spacing_ms = 400;  ///< [capture] trigger_spacing_ms: [0, 60000], 400
        int control_code = 0;          ///< [capture] control_code: start mode, 0 sweep | 1 point
        std::optional<double> target_heading;  ///< [capture] target_heading: [0, 360), unset
    } capture;

    struct Storage {
        std::string root = "/var/lib/firegimbal/images";  ///< [storage] root: folder
        int queue_depth = 100;  ///< [storage] queue_depth: frames per camera [1, 10000], 100
    } storage;

    struct Jxl {
        double distance = 0.0;  ///< [jxl] distance: [0, 25], 0 = lossless
        int effort = 1;         ///< [jxl] effort: [1, 9], 1
        int workers = 0;        ///< [jxl] workers: encoder threads [0, 64], 0 = one per core
    } jxl;

    struct Mqtt {
        std::vector<std::string> uris = {"tcp://127.0.0.1:1883"};  ///< [mqtt] uri: comma list
        std::string client_id;      ///< [mqtt] client_id: default "firegimbal-<tower>"
        std::string username;       ///< [mqtt] username
        std::string password_file;  ///< [mqtt] password_file: first line is the password
        std::string ca_file;        ///< [mqtt] ca_file: PEM, for ssl://
        int keepalive_s = 30;       ///< [mqtt] keepalive_s: [5, 3600], 30
        double reconnect_max_s = 30.0;   ///< [mqtt] reconnect_max_s: [1, 3600], 30
        double status_interval_s = 30.0;  ///< [mqtt] status_interval_s: [1, 86400], 30
        int outbox_max = 10000;  ///< [mqtt] outbox_max: CamEvents held while offline [1, 1000000]
    } mqtt;

    /// The simulated tower (--sim, firegimbal-sim, backend = sim).
    struct Sim {
        double slew_deg_s = 60.0;         ///< [sim] slew_deg_s: (0, 720], 60
        double accel_deg_s2 = 120.0;      ///< [sim] accel_deg_s2: (0, 10000], 120
        int settle_ms = 200;              ///< [sim] settle_ms: [0, 10000], 200
        double step_deg = 30.0;           ///< [sim] step_deg: `p` advance (0, 360], 30
        double telemetry_hz = 20.0;       ///< [sim] telemetry_hz: [1, 1000], 20
        double smoke_bearing_deg = 123.4;  ///< [sim] smoke_bearing_deg: [0, 360), 123.4
        double fov_deg = 40.0;             ///< [sim] fov_deg: horizontal field of view (1, 180], 40
    } sim;

    std::vector<CameraConfig> cameras;  ///< [camera.NAME] sections, 0..4
};

/// A configuration error: names the key, the line and what is allowed (exit 78).
class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace fg
