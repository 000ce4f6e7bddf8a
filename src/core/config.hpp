#pragma once
// The whole configuration as one struct. Each field names its key, unit,
// range and default. The key table (core/config_keys.cpp) is what the parser
// enforces; tests/unit/config_docs_test.cpp holds these comments and
// docs/configuration.md to it.
// Precedence: defaults < config file < --set SECTION.KEY=VALUE.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "core/sweep_plan_types.hpp"

namespace fg {

enum class CameraBackend { Sim, Aravis };

/// A camera's automatic exposure or gain (GenICam ExposureAuto / GainAuto).
enum class CameraAuto { Off, Once, Continuous };

/// [jxl] encoder: which JPEG XL encoder writes the frames (docs/encoding.md).
enum class JxlEncoderChoice { Auto, Fast, Libjxl };

/// [delivery] mode: what the tower sends of each saved image besides its CamEvent
/// (docs/delivery.md). `full` (chunked files) is a later step of issue 14.
// "none", "preview", "full" (None: an X11 macro)
enum class DeliveryMode { EventsOnly, Preview, Full };

struct CameraConfig {
    std::string name;                      ///< from [camera.NAME]: RGB, ACR, NIR, ...
    std::optional<CameraBackend> backend;  ///< backend = sim|aravis; unset: sim under --sim
    std::string device_id;                 ///< device_id: address or Aravis id (aravis)
    PixelFormat pixel_format = PixelFormat::Mono8;  ///< pixel_format = Mono8|RGB8; RGB camera: RGB8
    Rotation rotate = Rotation::Ccw90;              ///< rotate = ccw90|none
    std::uint32_t width = 1280;                     ///< width, px [16, 8192], 1280
    std::uint32_t height = 1024;                    ///< height, px [16, 8192], 1024
    // Aravis cameras only (docs/cameras.md); the sim backend ignores these.
    /// pixel_format as written to the camera: Mono8, RGB8 or BayerRG8|GR8|GB8|BG8 (Bayer is
    /// converted to RGB8 before encoding); empty = the same as pixel_format.
    std::string sensor_format = {};
    std::uint32_t offset_x = 0;                  ///< offset_x, px [0, 8192], 0: region's left edge
    std::uint32_t offset_y = 0;                  ///< offset_y, px [0, 8192], 0: region's top edge
    double exposure_us = 10000.0;                ///< exposure_us, us [1, 10000000], 10000
    CameraAuto exposure_auto = CameraAuto::Off;  ///< exposure_auto = off|once|continuous, off
    double gain = 0.0;                           ///< gain, camera units [0, 1000], 0
    CameraAuto gain_auto = CameraAuto::Off;      ///< gain_auto = off|once|continuous, off
    std::uint32_t packet_size = 1500;  ///< packet_size, bytes [576, 16384], 1500 (GigE only)
    int stream_buffers = 8;            ///< stream_buffers, buffers [2, 64], 8
    int frame_timeout_ms = 1000;       ///< frame_timeout_ms, ms [20, 60000], 1000
    int frame_retries = 2;       ///< frame_retries, [0, 10], 2: re-triggers of a bad kept frame
    bool discovery = false;      ///< discovery = true|false, false: allow id lookup by discovery
    double reopen_max_s = 10.0;  ///< reopen_max_s, s [0.1, 600], 10: reopen backoff cap
    bool operator==(const CameraConfig&) const = default;  ///< reload: a camera changed
};

/// [clock] unsynced: what capture does while the wall clock is not trusted.
enum class ClockPolicy { Hold, Flag };

struct Config {
    struct Tower {
        std::string name = "T01";  ///< [tower] name: [A-Za-z0-9_-]{1,32}, topic segment
    } tower;

    struct Serial {
        std::string device = "/dev/ttyACM0";  ///< [serial] device: path
        std::uint32_t baud = 115200;          ///< [serial] baud: a standard rate, 1200 to 921600
        double reopen_max_s = 10.0;           ///< [serial] reopen_max_s: backoff cap, s [0.1, 600]
    } serial;

    struct Motion {
        int stationary_is_moving =
            1;  ///< [motion] stationary_is_moving: is_moving value meaning still, 0|1
        double heading_tolerance_deg = 0.2;  ///< [motion] heading_tolerance_deg: [0, 10], 0.2
        double arrival_tolerance_deg = 1.0;  ///< [motion] arrival_tolerance_deg: [0.01, 180], 1
        int stable_samples = 3;              ///< [motion] stable_samples: [1, 1000], 3
        int stop_delay_ms = 100;             ///< [motion] stop_delay_ms: [100, 60000], 100
        double stop_timeout_s = 30.0;        ///< [motion] stop_timeout_s: [0.5, 3600], 30
        Travel travel = Travel::Continuous;  ///< [motion] travel: continuous|limited, continuous
        double limit_min_deg = 0.0;  ///< [motion] limit_min_deg: limited arc start, deg [0, 360), 0
        double limit_max_deg =
            0.0;  ///< [motion] limit_max_deg: limited arc end (clockwise), deg [0, 360), 0
        bool reuse_rest = true;  ///< [motion] reuse_rest: no new stop while provably at rest
        int rest_line_max_age_ms = 100;  ///< [motion] rest_line_max_age_ms: [0, 1000], 100
    } motion;

    /// The automatic sweep (docs/operations.md).
    struct Sweep {
        SweepKind plan = SweepKind::Firmware;  ///< [sweep] plan: firmware|headings, firmware
        std::vector<SweepStop>
            headings;            ///< [sweep] headings: "H[:DWELL_S[:CAPTURES]], ...", empty
        double start_deg = 0.0;  ///< [sweep] start_deg: first stepped heading, deg [0, 360), 0
        double step_deg =
            30.0;              ///< [sweep] step_deg: between stepped headings, deg [-360, 360], 30
        int count = 0;         ///< [sweep] count: stepped headings [0, 3600], 0 = use headings
        double dwell_s = 0.0;  ///< [sweep] dwell_s: least time at each stop, s [0, 86400], 0
        int captures = 1;      ///< [sweep] captures: cycles at each stop [1, 100], 1
        double resume_after_s = 0.0;  ///< [sweep] resume_after_s: back to the sweep after a point,
                                      ///< s [0, 604800], 0 = never
    } sweep;

    struct Homing {
        double wait_s = 60.0;  ///< [homing] wait_s: wait between q and y, s [0, 3600], 60
    } homing;

    /// Motor controller faults and warnings (core/motor_health.hpp).
    struct Health {
        double telemetry_stale_s = 2.0;  ///< [health] telemetry_stale_s: s [0.1, 3600], 2
        long long xerr_max =
            500;  ///< [health] xerr_max: |Xerr| fault threshold, counts [0, 1000000000], 500
        int clear_samples =
            5;  ///< [health] clear_samples: good lines to clear a fault [1, 1000], 5
        bool rehome_on_recovery = false;  ///< [health] rehome_on_recovery: true|false, false
        double temp_max_c = 60.0;         ///< [health] temp_max_c: warning above, C [-50, 150], 60
        double humid_max_pct = 90.0;      ///< [health] humid_max_pct: warning above, % [0, 100], 90
        long long fan_max_pwm =
            255;  ///< [health] fan_max_pwm: warning at or above [0, 1000000], 255
    } health;

    struct Capture {
        double interval_s = 10.0;      ///< [capture] interval_s: [0, 86400], 10; 0 = back to back
        int settle_frames = 3;         ///< [capture] settle_frames: [0, 100], 3
        int trigger_spacing_ms = 400;  ///< [capture] trigger_spacing_ms: [0, 60000], 400
        double backlog_wait_s = 10.0;  ///< [capture] backlog_wait_s: [0, 3600], 10; 0 = never
        int realtime_priority = 1;     ///< [capture] realtime_priority: [0, 99], 1; 0 = off
        int control_code = 0;          ///< [capture] control_code: start mode, 0 sweep | 1 point
        std::optional<double> target_heading;  ///< [capture] target_heading: [0, 360), unset
    } capture;

    struct Storage {
        std::string root = "/var/lib/firegimbal/images";  ///< [storage] root: folder
        int queue_depth = 100;   ///< [storage] queue_depth: frames per camera [1, 10000], 100
        int max_total_mb = 0;    ///< [storage] max_total_mb: MiB [0, 100000000], 0 = no limit
        int min_free_mb = 1024;  ///< [storage] min_free_mb: MiB [0, 100000000], 1024; 0 = none
        int max_age_days = 0;    ///< [storage] max_age_days: [0, 36500], 0 = keep forever
    } storage;

    struct Jxl {
        double distance = 0.0;  ///< [jxl] distance: [0, 25], 0 = lossless
        int effort = 1;         ///< [jxl] effort: [1, 9], 1
        int workers = 0;        ///< [jxl] workers: encoder threads [0, 64], 0 = one per core
        /// [jxl] encoder: auto | fast | libjxl; auto = fast when distance 0 and effort 1
        JxlEncoderChoice encoder = JxlEncoderChoice::Auto;
    } jxl;

    struct Mqtt {
        std::vector<std::string> uris = {"tcp://127.0.0.1:1883"};  ///< [mqtt] uri: comma list
        std::string client_id;            ///< [mqtt] client_id: default "firegimbal-<tower>"
        std::string username;             ///< [mqtt] username
        std::string password_file;        ///< [mqtt] password_file: first line is the password
        std::string ca_file;              ///< [mqtt] ca_file: PEM, for ssl://
        int keepalive_s = 30;             ///< [mqtt] keepalive_s: [5, 3600], 30
        double reconnect_max_s = 30.0;    ///< [mqtt] reconnect_max_s: [1, 3600], 30
        double status_interval_s = 30.0;  ///< [mqtt] status_interval_s: [1, 86400], 30
        int outbox_max = 10000;  ///< [mqtt] outbox_max: CamEvents held while offline [1, 1000000]
        /// [mqtt] outbox_max_bytes: bytes of CamEvent JSON held, [1024, 1000000000], 16 MiB
        long long outbox_max_bytes = 16LL * 1024 * 1024;
        std::string outbox_dir;  ///< [mqtt] outbox_dir: path; empty = "<storage root>/.outbox"
        int version = 4;         ///< [mqtt] version: "3.1.1" (4) or "5" (5), 3.1.1
        double reconnect_min_s = 0.5;  ///< [mqtt] reconnect_min_s: [0.1, 3600], 0.5
        std::string cert_file;         ///< [mqtt] cert_file: PEM client certificate, optional
        std::string key_file;          ///< [mqtt] key_file: PEM client key; empty = in cert_file
        bool verify_hostname = true;   ///< [mqtt] verify_hostname: true|false, true
        /// [mqtt] command_max_age_s: a Command whose `ts` is older is refused
        /// ("expired"), [0, 86400], 120; 0 = no age check
        double command_max_age_s = 120.0;
    } mqtt;

    /// The simulated tower (--sim, firegimbal-sim, backend = sim).
    struct Sim {
        double slew_deg_s = 60.0;          ///< [sim] slew_deg_s: (0, 720], 60
        double accel_deg_s2 = 120.0;       ///< [sim] accel_deg_s2: (0, 10000], 120
        int settle_ms = 200;               ///< [sim] settle_ms: [0, 10000], 200
        double step_deg = 30.0;            ///< [sim] step_deg: `p` advance (0, 360], 30
        double telemetry_hz = 20.0;        ///< [sim] telemetry_hz: [1, 1000], 20
        double smoke_bearing_deg = 123.4;  ///< [sim] smoke_bearing_deg: [0, 360), 123.4
        double fov_deg = 40.0;             ///< [sim] fov_deg: horizontal field of view (1, 180], 40
        int frame_cache_mb = 256;  ///< [sim] frame_cache_mb: views drawn once [0, 65536], 256
        std::string control_fifo;  ///< [sim] control_fifo: fault-injection FIFO path, empty = none
        std::string link;          ///< [sim] link: symlink to the --sim pty, empty = none
        double start_heading_deg = 0.0;  ///< [sim] start_heading_deg: [0, 360), 0
    } sim;

    std::vector<CameraConfig> cameras;  ///< [camera.NAME] sections, 0..4

    // Issue 10 items 5-7 (core/config_keys_live.cpp, docs/operations.md).
    struct Clock {
        /// [clock] earliest: days since 1970 (written YYYY-MM-DD); unset = the build date
        std::optional<std::int64_t> earliest_day;
        ClockPolicy unsynced = ClockPolicy::Hold;  ///< [clock] unsynced: hold|flag, hold
        bool require_sync = false;                 ///< [clock] require_sync: true|false, false
    } clock;
    struct Metrics {
        std::string textfile;  ///< [metrics] textfile: path; empty = off
    } metrics;
    // Issue 14 (core/config_keys_delivery.cpp, docs/delivery.md).
    struct Delivery {
        DeliveryMode mode = DeliveryMode::EventsOnly;  ///< [delivery] mode: none|preview|full
        int preview_px = 640;           ///< [delivery] preview_px: long side, px [32, 4096], 640
        double preview_distance = 2.0;  ///< [delivery] preview_distance: [0.1, 25], 2
        int preview_qos = 0;            ///< [delivery] preview_qos: 0|1, 0
        int chunk_kb = 256;             ///< [delivery] chunk_kb: KiB per chunk [1, 65536], 256
        int max_kbps = 0;  ///< [delivery] max_kbps: kbit/s of chunks [0, 10000000], 0 = no cap
        // The panorama (docs/delivery.md "Panorama"), independent of `mode`:
        bool panorama = true;       ///< [delivery] panorama: true|false, true
        int panorama_height = 256;  ///< [delivery] panorama_height: tile rows, px [32, 2048], 256
        int panorama_keep = 48;  ///< [delivery] panorama_keep: newest kept per camera [1, 100000]
    } delivery;
    struct Log {
        std::string level = "info";  ///< [log] level: trace|debug|info|warn|error|critical|off
    } log;
};

/// A configuration error: names the key, the line and what is allowed (exit 78).
class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace fg
