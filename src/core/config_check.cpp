#include "core/config_check.hpp"

#include <arpa/inet.h>

#include <algorithm>

#include "core/config_keys.hpp"
#include "core/config_values.hpp"
#include "core/cycle_settings.hpp"
#include "core/panorama_message.hpp"  // kPanoramaFolder
#include "core/sweep_plan_config.hpp"
#include "core/sweep_plan_travel.hpp"
#include "core/time.hpp"

namespace fg {

namespace {

using Problems = std::vector<ConfigProblem>;
using config::format_number;

void check_names(const Config& c, Problems& out) {
    if (!config::is_name(c.tower.name, config::kMaxTowerName))
        out.push_back({"tower", "name", "[tower] name must match [A-Za-z0-9_-]{1,32}"});
    if (c.cameras.size() > config::kMaxCameras)
        out.push_back({"camera." + c.cameras.back().name, "",
                       "at most 4 [camera.NAME] sections are allowed"});
}

bool is_ipv4(const std::string& s) {
    in_addr a{};
    return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

// Opening by anything but an IPv4 address needs Aravis's device lookup, which
// broadcasts discovery on every interface: only when the operator asks.
void check_camera(const Config& c, std::size_t i, const RunContext& run, Problems& out) {
    const CameraConfig& cam = c.cameras[i];
    const std::string section = "camera." + cam.name;
    if (!config::is_name(cam.name, config::kMaxCameraName))
        out.push_back(
            {section, "", "camera name '" + cam.name + "' must match [A-Za-z0-9_-]{1,16}"});
    if (config::iequals(cam.name, kPanoramaFolder))  // <root>/panorama/ holds the panoramas
        out.push_back({section, "",
                       "camera name '" + cam.name +
                           "' is reserved: <root>/panorama/ holds the panoramas "
                           "(docs/delivery.md); choose another name"});
    for (std::size_t j = 0; j < i; ++j)
        if (c.cameras[j].name == cam.name)
            out.push_back({section, "", "[" + section + "] appears twice"});
    if (effective_backend(cam, run) != CameraBackend::Aravis) return;
    if (cam.device_id.empty()) {
        const char* which = cam.backend ? "" : " (the default without --sim)";
        out.push_back({section, "backend",
                       "[" + section + "] backend = aravis" + which +
                           " requires device_id (an IPv4 address, or an Aravis device id / "
                           "serial number with discovery = true)"});
    } else if (!is_ipv4(cam.device_id) && !cam.discovery) {
        out.push_back({section, "device_id",
                       "[" + section + "] device_id = '" + cam.device_id +
                           "' is not an IPv4 address; opening by Aravis id or serial number runs "
                           "network discovery: set discovery = true to allow it"});
    }
}

void check_cameras(const Config& c, const RunContext& run, Problems& out) {
    if (c.cameras.empty() && !run.sim)
        out.push_back(
            {"", "", "no [camera.NAME] section: configure 1 to 4 cameras, or run with --sim"});
    for (std::size_t i = 0; i < c.cameras.size(); ++i)
        check_camera(c, i, run, out);
}

// The capture cycle raises stop_delay to its 100 ms floor and needs the stop
// timeout to be longer, or every cycle would abort before it could trigger.
void check_timing(const Config& c, Problems& out) {
    const Millis delay = std::max(Millis(c.motion.stop_delay_ms), kMinStopDelay);
    if (ms_from_seconds(c.motion.stop_timeout_s) > delay) return;
    out.push_back({"motion", "stop_timeout_s",
                   "[motion] stop_timeout_s = " + format_number(c.motion.stop_timeout_s) +
                       " s must be longer than stop_delay_ms = " + std::to_string(delay.count()) +
                       " ms"});
}

void check_sweep(const Config& c, Problems& out) {
    const SweepPlanSettings plan = sweep_plan_settings(c);
    if (plan.kind == SweepKind::Headings && plan.stops.empty())
        out.push_back({"sweep", "plan",
                       "[sweep] plan = headings needs stops: set headings (e.g. 0, 90, 180, 270) "
                       "or count > 0 with start_deg and step_deg"});
    if (c.sweep.count > 0 && c.sweep.step_deg == 0.0)
        out.push_back({"sweep", "step_deg",
                       "[sweep] step_deg = 0 with count > 0 visits one heading: allowed a "
                       "non-zero step"});
    const TravelSettings travel = travel_settings(c);
    for (const SweepStop& stop : plan.stops) {
        if (auto why = unreachable_reason(stop.heading_deg, travel)) {
            out.push_back({"sweep", c.sweep.count > 0 ? "start_deg" : "headings",
                           "[sweep] " + *why + " ([motion] limit_min_deg/limit_max_deg)"});
            break;  // one line names the limits; every further stop would repeat it
        }
    }
}

void check_capture(const Config& c, Problems& out) {
    if (c.capture.control_code == 1 && !c.capture.target_heading)
        out.push_back(
            {"capture", "control_code",
             "[capture] control_code = 1 (directed) requires target_heading in [0, 360)"});
    if (!c.capture.target_heading) return;
    if (auto why = unreachable_reason(*c.capture.target_heading, travel_settings(c)))
        out.push_back({"capture", "target_heading", "[capture] target_heading: " + *why});
}

// The fast encoder is lossless with one fixed speed; libjxl takes every setting.
void check_jxl(const Config& c, Problems& out) {
    if (c.jxl.encoder == JxlEncoderChoice::Fast && (c.jxl.distance != 0.0 || c.jxl.effort != 1))
        out.push_back({"jxl", "encoder",
                       "[jxl] encoder = fast is lossless with one fixed speed: it requires "
                       "distance = 0 and effort = 1 (use encoder = libjxl for other settings)"});
}

void check_mqtt(const Config& c, Problems& out) {
    if (c.mqtt.reconnect_min_s > c.mqtt.reconnect_max_s)
        out.push_back(
            {"mqtt", "reconnect_min_s",
             "[mqtt] reconnect_min_s = " + format_number(c.mqtt.reconnect_min_s) +
                 " must not exceed reconnect_max_s = " + format_number(c.mqtt.reconnect_max_s)});
    if (!c.mqtt.key_file.empty() && c.mqtt.cert_file.empty())
        out.push_back(
            {"mqtt", "key_file", "[mqtt] key_file is set but cert_file is not: give both"});
}

}  // namespace

std::vector<ConfigProblem> config_problems(const Config& c, const RunContext& run) {
    Problems out;
    check_names(c, out);
    check_cameras(c, run, out);
    check_timing(c, out);
    check_sweep(c, out);
    check_capture(c, out);
    check_jxl(c, out);
    check_mqtt(c, out);
    return out;
}

std::string locate(const ConfigProblem& p, const ConfigOrigins& origins,
                   std::string_view fallback) {
    auto it = origins.find(p.section + "." + p.key);
    if (p.key.empty() || it == origins.end()) it = origins.find(p.section);
    const std::string where = it != origins.end() ? it->second : std::string(fallback);
    return where + ": " + p.message;
}

CameraBackend effective_backend(const CameraConfig& cam, const RunContext& run) {
    return cam.backend.value_or(run.sim ? CameraBackend::Sim : CameraBackend::Aravis);
}

std::string effective_client_id(const Config& c) {
    return c.mqtt.client_id.empty() ? "firegimbal-" + c.tower.name : c.mqtt.client_id;
}

std::string effective_outbox_dir(const Config& c) {
    return c.mqtt.outbox_dir.empty() ? c.storage.root + "/.outbox" : c.mqtt.outbox_dir;
}

CameraConfig default_camera(std::string name) {
    CameraConfig cam;
    cam.pixel_format = name == "RGB" ? PixelFormat::RGB8 : PixelFormat::Mono8;
    cam.name = std::move(name);
    return cam;
}

}  // namespace fg
