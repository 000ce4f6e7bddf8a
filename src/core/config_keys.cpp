#include "core/config_keys.hpp"

#include <algorithm>

#include "core/config_key_kinds.hpp"
#include "core/config_keys_delivery.hpp"
#include "core/config_keys_live.hpp"
#include "core/config_keys_motion.hpp"
#include "core/config_keys_sim_control.hpp"
#include "core/config_keys_storage.hpp"
#include "core/sweep_plan.hpp"

namespace fg::config {

namespace {

// Field accessors for the table below: FG_CFG(capture.settle_frames) -> int&.
#define FG_CFG(path)          \
    [](Config & c) -> auto& { \
        return c.path;        \
    }
#define FG_CAM(member)              \
    [](CameraConfig & c) -> auto& { \
        return c.member;            \
    }

std::vector<GlobalKey> tower_serial_motion_keys() {
    return {
        name_key<Config>(
            {"tower", "name", "", "tower name: the MQTT topic segment GGS/FWT/<name>/"},
            kMaxTowerName, FG_CFG(tower.name)),
        text_key<Config>({"serial", "device", "path", "motor controller serial port"}, true,
                         FG_CFG(serial.device)),
        int_choice_key<Config>(
            {"serial", "baud", "bit/s", "serial line speed"},
            {1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600},
            FG_CFG(serial.baud)),
        num_key<Config>({"serial", "reopen_max_s", "s", "longest wait between reopen attempts"},
                        {0.1, 600}, FG_CFG(serial.reopen_max_s)),
        int_key<Config>({"motion", "stationary_is_moving", "",
                         "the is_moving telemetry value that means stationary (firmware: 1)"},
                        0, 1, FG_CFG(motion.stationary_is_moving)),
        num_key<Config>({"motion", "heading_tolerance_deg", "deg",
                         "largest heading change between samples still counted as holding still"},
                        {0, 10}, FG_CFG(motion.heading_tolerance_deg)),
        int_key<Config>({"motion", "stable_samples", "samples",
                         "telemetry samples the heading must hold still before triggering"},
                        1, 1000, FG_CFG(motion.stable_samples)),
        int_key<Config>(
            {"motion", "stop_delay_ms", "ms", "earliest trigger after the stop request"}, 100,
            60000, FG_CFG(motion.stop_delay_ms)),
        num_key<Config>({"motion", "stop_timeout_s", "s",
                         "a cycle whose gimbal is not stationary by then is aborted"},
                        {0.5, 3600}, FG_CFG(motion.stop_timeout_s)),
        enum_key<Config>({"motion", "travel", "",
                          "continuous (slip ring: short way round) or limited (cable stop)"},
                         std::vector<std::pair<std::string, Travel>>{
                             {"continuous", Travel::Continuous}, {"limited", Travel::Limited}},
                         FG_CFG(motion.travel), "continuous"),
        num_key<Config>(
            {"motion", "limit_min_deg", "deg",
             "limited travel: the reachable arc starts here (equal limits: stop there)"},
            {0, 360, false, true}, FG_CFG(motion.limit_min_deg)),
        num_key<Config>({"motion", "limit_max_deg", "deg",
                         "limited travel: the reachable arc ends here, clockwise from limit_min"},
                        {0, 360, false, true}, FG_CFG(motion.limit_max_deg)),
    };
}

// [sweep] headings: "H[:DWELL_S[:CAPTURES]], ..." parsed by core/sweep_plan.
GlobalKey sweep_headings_key() {
    auto spec = make_spec<Config>(
        {"sweep", "headings", "deg",
         "headings plan: the stops in order, HEADING[:DWELL_S[:CAPTURES]]"},
        "a list of HEADING[:DWELL_S[:CAPTURES]] separated by commas or blanks", "empty");
    spec.set = [](Config& c, std::string_view v) -> std::optional<std::string> {
        auto parsed = parse_sweep_stops(v);
        if (auto* err = std::get_if<std::string>(&parsed)) return *err;
        c.sweep.headings = std::get<std::vector<SweepStop>>(std::move(parsed));
        return std::nullopt;
    };
    return spec;
}

std::vector<GlobalKey> sweep_homing_health_keys() {
    return {
        enum_key<Config>(
            {"sweep", "plan", "",
             "firmware (`p` advances the controller) or headings (the daemon sends kd)"},
            std::vector<std::pair<std::string, SweepKind>>{{"firmware", SweepKind::Firmware},
                                                           {"headings", SweepKind::Headings}},
            FG_CFG(sweep.plan), "firmware"),
        sweep_headings_key(),
        num_key<Config>({"sweep", "start_deg", "deg", "first stepped heading (with count > 0)"},
                        {0, 360, false, true}, FG_CFG(sweep.start_deg)),
        num_key<Config>(
            {"sweep", "step_deg", "deg", "between stepped headings; negative = counter-clockwise"},
            {-360, 360}, FG_CFG(sweep.step_deg)),
        int_key<Config>({"sweep", "count", "stops", "stepped headings; 0 = use the headings list"},
                        0, 3600, FG_CFG(sweep.count)),
        num_key<Config>({"sweep", "dwell_s", "s", "least time at each stop before moving on"},
                        {0, 86400}, FG_CFG(sweep.dwell_s)),
        int_key<Config>({"sweep", "captures", "cycles", "capture cycles at each stop"}, 1, 100,
                        FG_CFG(sweep.captures)),
        num_key<Config>({"sweep", "resume_after_s", "s",
                         "back to the sweep this long after an operator pointed; 0 = never"},
                        {0, 604800}, FG_CFG(sweep.resume_after_s)),
        num_key<Config>({"homing", "wait_s", "s", "homing: the wait between `q` and `y`"},
                        {0, 3600}, FG_CFG(homing.wait_s)),
        num_key<Config>(
            {"health", "telemetry_stale_s", "s", "no valid telemetry this long is a fault"},
            {0.1, 3600}, FG_CFG(health.telemetry_stale_s)),
        int_key<Config>(
            {"health", "xerr_max", "counts", "a larger |Xerr| is a position-error fault"}, 0,
            1000000000, FG_CFG(health.xerr_max)),
        int_key<Config>({"health", "clear_samples", "lines",
                         "good telemetry lines in a row that clear a fault"},
                        1, 1000, FG_CFG(health.clear_samples)),
        enum_key<Config>(
            {"health", "rehome_on_recovery", "",
             "run the homing sequence before capture resumes after a fault"},
            std::vector<std::pair<std::string, bool>>{{"true", true}, {"false", false}},
            FG_CFG(health.rehome_on_recovery), "false"),
        num_key<Config>({"health", "temp_max_c", "C", "temperature warning above this"}, {-50, 150},
                        FG_CFG(health.temp_max_c)),
        num_key<Config>({"health", "humid_max_pct", "%", "humidity warning above this"}, {0, 100},
                        FG_CFG(health.humid_max_pct)),
        int_key<Config>({"health", "fan_max_pwm", "", "fan warning at or above this duty"}, 0,
                        1000000, FG_CFG(health.fan_max_pwm)),
    };
}

std::vector<GlobalKey> capture_storage_jxl_keys() {
    return {
        num_key<Config>(
            {"capture", "interval_s", "s", "time between cycle starts; 0 = back to back"},
            {0, 86400}, FG_CFG(capture.interval_s)),
        int_key<Config>(
            {"capture", "settle_frames", "frames", "frames dropped before the kept one"}, 0, 100,
            FG_CFG(capture.settle_frames)),
        int_key<Config>({"capture", "trigger_spacing_ms", "ms", "time between camera triggers"}, 0,
                        60000, FG_CFG(capture.trigger_spacing_ms)),
        num_key<Config>({"capture", "backlog_wait_s", "s",
                         "a due cycle waits at most this long for the encoder queues; 0 = never"},
                        {0, 3600}, FG_CFG(capture.backlog_wait_s)),
        int_key<Config>({"capture", "realtime_priority", "",
                         "SCHED_FIFO priority of the control loop and the camera threads; 0 = "
                         "normal priority"},
                        0, 99, FG_CFG(capture.realtime_priority)),
        int_key<Config>({"capture", "control_code", "",
                         "start-up mode: 0 automatic sweep, 1 directed (point at target_heading)"},
                        0, 1, FG_CFG(capture.control_code)),
        optional_num_key<Config>({"capture", "target_heading", "deg",
                                  "heading for directed mode; required when control_code = 1"},
                                 {0, 360, false, true}, FG_CFG(capture.target_heading)),
        text_key<Config>({"storage", "root", "path", "images go to <root>/<CAMERA>/<unix_ms>.jxl"},
                         true, FG_CFG(storage.root)),
        int_key<Config>({"storage", "queue_depth", "frames",
                         "per-camera frame queue; when full the oldest frame is dropped"},
                        1, 10000, FG_CFG(storage.queue_depth)),
        num_key<Config>({"jxl", "distance", "", "JPEG XL Butteraugli distance; 0 = lossless"},
                        {0, 25}, FG_CFG(jxl.distance)),
        int_key<Config>(
            {"jxl", "effort", "", "JPEG XL encoder effort (7+ takes seconds per frame)"}, 1, 9,
            FG_CFG(jxl.effort)),
        int_key<Config>({"jxl", "workers", "threads", "encoder threads; 0 = one per core"}, 0, 64,
                        FG_CFG(jxl.workers)),
        enum_key<Config>(
            {"jxl", "encoder", "",
             "fast (our lossless encoder; needs distance 0, effort 1) or libjxl; auto = fast "
             "when distance = 0 and effort = 1, else libjxl"},
            std::vector<std::pair<std::string, JxlEncoderChoice>>{
                {"auto", JxlEncoderChoice::Auto},
                {"fast", JxlEncoderChoice::Fast},
                {"libjxl", JxlEncoderChoice::Libjxl}},
            FG_CFG(jxl.encoder), "auto"),
    };
}

std::vector<GlobalKey> mqtt_keys() {
    return {
        uri_list_key<Config>({"mqtt", "uri", "", "broker URIs; more than one = failover list"},
                             FG_CFG(mqtt.uris)),
        text_key<Config>(
            {"mqtt", "client_id", "", "MQTT client id; empty = firegimbal-<tower name>"}, false,
            FG_CFG(mqtt.client_id), "firegimbal-<tower name>"),
        text_key<Config>({"mqtt", "username", "", "broker user name; empty = anonymous"}, false,
                         FG_CFG(mqtt.username)),
        text_key<Config>({"mqtt", "password_file", "path", "file whose first line is the password"},
                         false, FG_CFG(mqtt.password_file)),
        text_key<Config>({"mqtt", "ca_file", "path", "PEM CA bundle for ssl:// and wss://"}, false,
                         FG_CFG(mqtt.ca_file)),
        int_key<Config>({"mqtt", "keepalive_s", "s", "MQTT keep-alive interval"}, 5, 3600,
                        FG_CFG(mqtt.keepalive_s)),
        num_key<Config>({"mqtt", "reconnect_max_s", "s", "longest wait between reconnect attempts"},
                        {1, 3600}, FG_CFG(mqtt.reconnect_max_s)),
        num_key<Config>(
            {"mqtt", "status_interval_s", "s", "Status is republished at least this often"},
            {1, 86400}, FG_CFG(mqtt.status_interval_s)),
        int_key<Config>({"mqtt", "outbox_max", "events",
                         "CamEvents held while the broker is unreachable; oldest dropped"},
                        1, 1000000, FG_CFG(mqtt.outbox_max)),
        int_key<Config>({"mqtt", "outbox_max_bytes", "bytes",
                         "CamEvent bytes held while the broker is unreachable; oldest dropped"},
                        1024, 1000000000, FG_CFG(mqtt.outbox_max_bytes)),
        text_key<Config>(
            {"mqtt", "outbox_dir", "path", "durable outbox folder; empty = <storage root>/.outbox"},
            false, FG_CFG(mqtt.outbox_dir), "<storage root>/.outbox"),
        enum_key<Config>({"mqtt", "version", "", "MQTT protocol version"},
                         std::vector<std::pair<std::string, int>>{{"3.1.1", 4}, {"5", 5}},
                         FG_CFG(mqtt.version), "3.1.1"),
        num_key<Config>({"mqtt", "reconnect_min_s", "s", "first wait between reconnect attempts"},
                        {0.1, 3600}, FG_CFG(mqtt.reconnect_min_s)),
        text_key<Config>({"mqtt", "cert_file", "path", "PEM client certificate for ssl://"}, false,
                         FG_CFG(mqtt.cert_file)),
        text_key<Config>({"mqtt", "key_file", "path", "PEM client key; empty = inside cert_file"},
                         false, FG_CFG(mqtt.key_file)),
        enum_key<Config>(
            {"mqtt", "verify_hostname", "", "check the broker certificate's name"},
            std::vector<std::pair<std::string, bool>>{{"true", true}, {"false", false}},
            FG_CFG(mqtt.verify_hostname), "true"),
        num_key<Config>({"mqtt", "command_max_age_s", "s",
                         "a Command whose ts is older is refused as expired; 0 = no age check"},
                        {0, 86400}, FG_CFG(mqtt.command_max_age_s)),
    };
}

std::vector<GlobalKey> sim_keys() {
    return {
        num_key<Config>({"sim", "slew_deg_s", "deg/s", "simulated gimbal top speed"},
                        {0, 720, true}, FG_CFG(sim.slew_deg_s)),
        num_key<Config>({"sim", "accel_deg_s2", "deg/s^2", "simulated gimbal acceleration"},
                        {0, 10000, true}, FG_CFG(sim.accel_deg_s2)),
        int_key<Config>({"sim", "settle_ms", "ms", "simulated settling after arrival"}, 0, 10000,
                        FG_CFG(sim.settle_ms)),
        num_key<Config>({"sim", "step_deg", "deg", "how far `p` advances the simulated sweep"},
                        {0, 360, true}, FG_CFG(sim.step_deg)),
        num_key<Config>({"sim", "telemetry_hz", "Hz", "simulated telemetry line rate"}, {1, 1000},
                        FG_CFG(sim.telemetry_hz)),
        num_key<Config>({"sim", "smoke_bearing_deg", "deg", "bearing of the simulated smoke plume"},
                        {0, 360, false, true}, FG_CFG(sim.smoke_bearing_deg)),
        num_key<Config>({"sim", "fov_deg", "deg", "simulated cameras' horizontal field of view"},
                        {1, 180, true}, FG_CFG(sim.fov_deg)),
    };
}

// After the last key of `section`: each area's own key file (config_keys_<area>.cpp) adds
// to a section this file starts, and --help and the docs list every section once.
void insert_after_section(std::vector<GlobalKey>& all, std::string_view section,
                          const std::vector<GlobalKey>& keys) {
    const auto last = std::find_if(all.rbegin(), all.rend(), [&](const GlobalKey& k) {
                          return k.section == section;
                      }).base();
    all.insert(last, keys.begin(), keys.end());
}

std::vector<GlobalKey> build_global_keys() {
    std::vector<GlobalKey> all;
    for (auto part :
         {tower_serial_motion_keys(), capture_storage_jxl_keys(), sweep_homing_health_keys(),
          mqtt_keys(), sim_keys(), sim_control_keys(), live_keys()})
        all.insert(all.end(), part.begin(), part.end());
    insert_after_section(all, "storage", storage_retention_keys());
    insert_after_section(all, "motion", motion_arrival_keys());
    insert_after_section(all, "mqtt", delivery_keys());
    return all;
}

// Bayer mosaics are converted to RGB8 before encoding: they set pixel_format = RGB8 and
// keep the word in sensor_format (what the Aravis backend writes to the camera).
CameraKey pixel_format_key(const std::string& s) {
    const std::vector<std::string> words = {"Mono8",    "RGB8",     "BayerRG8",
                                            "BayerGR8", "BayerGB8", "BayerBG8"};
    auto spec = enum_key<CameraConfig>(
        {s, "pixel_format", "",
         "sensor pixel format; Bayer formats (aravis) are converted to RGB8 before encoding"},
        std::vector<std::pair<std::string, PixelFormat>>{{"Mono8", PixelFormat::Mono8},
                                                         {"RGB8", PixelFormat::RGB8}},
        FG_CAM(pixel_format), "RGB8 for a camera named RGB, else Mono8");
    spec.allowed = "one of Mono8, RGB8, BayerRG8, BayerGR8, BayerGB8, BayerBG8";
    spec.set = [words, allowed = spec.allowed](CameraConfig& c,
                                               std::string_view v) -> std::optional<std::string> {
        for (const auto& w : words) {
            if (!iequals(v, w)) continue;
            c.pixel_format = w == "Mono8" ? PixelFormat::Mono8 : PixelFormat::RGB8;
            c.sensor_format = w;
            return std::nullopt;
        }
        return "must be " + allowed;
    };
    return spec;
}

std::vector<std::pair<std::string, CameraAuto>> auto_words() {
    return {{"off", CameraAuto::Off},
            {"once", CameraAuto::Once},
            {"continuous", CameraAuto::Continuous}};
}

// The Aravis backend's keys (docs/cameras.md); the sim backend ignores them.
std::vector<CameraKey> aravis_camera_keys(const std::string& s) {
    return {
        int_key<CameraConfig>({s, "offset_x", "px", "region's left edge on the sensor (aravis)"}, 0,
                              8192, FG_CAM(offset_x)),
        int_key<CameraConfig>({s, "offset_y", "px", "region's top edge on the sensor (aravis)"}, 0,
                              8192, FG_CAM(offset_y)),
        num_key<CameraConfig>(
            {s, "exposure_us", "us", "fixed exposure time; used when exposure_auto = off (aravis)"},
            {1, 1e7}, FG_CAM(exposure_us)),
        enum_key<CameraConfig>({s, "exposure_auto", "", "camera's automatic exposure (aravis)"},
                               auto_words(), FG_CAM(exposure_auto), "off"),
        num_key<CameraConfig>(
            {s, "gain", "", "fixed gain in the camera's units; used when gain_auto = off (aravis)"},
            {0, 1000}, FG_CAM(gain)),
        enum_key<CameraConfig>({s, "gain_auto", "", "camera's automatic gain (aravis)"},
                               auto_words(), FG_CAM(gain_auto), "off"),
        int_key<CameraConfig>(
            {s, "packet_size", "bytes", "GigE Vision stream packet size, set explicitly (aravis)"},
            576, 16384, FG_CAM(packet_size)),
        int_key<CameraConfig>(
            {s, "stream_buffers", "buffers", "frame buffers queued on the stream (aravis)"}, 2, 64,
            FG_CAM(stream_buffers)),
        int_key<CameraConfig>({s, "frame_timeout_ms", "ms",
                               "a trigger with no frame by then is a counted error (aravis)"},
                              20, 60000, FG_CAM(frame_timeout_ms)),
        int_key<CameraConfig>(
            {s, "frame_retries", "", "re-triggers of a missing or incomplete kept frame (aravis)"},
            0, 10, FG_CAM(frame_retries)),
        enum_key<CameraConfig>(
            {s, "discovery", "",
             "allow a device_id that is not an IPv4 address (network discovery) (aravis)"},
            std::vector<std::pair<std::string, bool>>{{"false", false}, {"true", true}},
            FG_CAM(discovery), "false"),
        num_key<CameraConfig>(
            {s, "reopen_max_s", "s", "longest wait between reopen attempts (aravis)"}, {0.1, 600},
            FG_CAM(reopen_max_s)),
    };
}

std::vector<CameraKey> build_camera_keys() {
    const std::string s = "camera.NAME";
    using B = std::optional<CameraBackend>;
    std::vector<CameraKey> keys = {
        enum_key<CameraConfig>({s, "backend", "", "sim or aravis; unset: sim under --sim"},
                               std::vector<std::pair<std::string, B>>{
                                   {"sim", CameraBackend::Sim}, {"aravis", CameraBackend::Aravis}},
                               FG_CAM(backend), "unset"),
        text_key<CameraConfig>({s, "device_id", "",
                                "Aravis device id or camera address; required "
                                "for backend = aravis"},
                               false, FG_CAM(device_id)),
        pixel_format_key(s),
        enum_key<CameraConfig>({s, "rotate", "", "stored orientation: ccw90 = rotated 90 deg CCW"},
                               std::vector<std::pair<std::string, Rotation>>{
                                   {"ccw90", Rotation::Ccw90}, {"none", Rotation::None}},
                               FG_CAM(rotate), "ccw90"),
        int_key<CameraConfig>({s, "width", "px", "image width (the sim backend renders this size)"},
                              16, 8192, FG_CAM(width)),
        int_key<CameraConfig>(
            {s, "height", "px", "image height (the sim backend renders this size)"}, 16, 8192,
            FG_CAM(height)),
    };
    for (auto& k : aravis_camera_keys(s))
        keys.push_back(std::move(k));
    return keys;
}

#undef FG_CFG
#undef FG_CAM

}  // namespace

const std::vector<GlobalKey>& global_keys() {
    static const std::vector<GlobalKey> keys = build_global_keys();
    return keys;
}

const std::vector<CameraKey>& camera_keys() {
    static const std::vector<CameraKey> keys = build_camera_keys();
    return keys;
}

const GlobalKey* find_global_key(std::string_view section, std::string_view key) {
    const auto& keys = global_keys();
    auto it = std::find_if(keys.begin(), keys.end(), [&](const GlobalKey& k) {
        return k.section == section && k.key == key;
    });
    return it == keys.end() ? nullptr : &*it;
}

const CameraKey* find_camera_key(std::string_view key) {
    const auto& keys = camera_keys();
    auto it =
        std::find_if(keys.begin(), keys.end(), [&](const CameraKey& k) { return k.key == key; });
    return it == keys.end() ? nullptr : &*it;
}

}  // namespace fg::config
