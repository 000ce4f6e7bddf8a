#include "core/config_reload.hpp"

#include <algorithm>
#include <functional>
#include <optional>

namespace fg {

namespace {

struct Row {
    std::string id;
    ReloadKind kind;
    std::function<bool(const Config&, const Config&)> same;
    std::function<void(Config& to, const Config& from)> copy;  ///< restart keys: keep running
};

// FG_ROW(capture, interval_s, Live): the key capture.interval_s, compared on c.capture.interval_s.
#define FG_ROW(section, key, field, kind)                                                     \
    Row {                                                                                     \
#section "." #key, ReloadKind::kind,                                                  \
            [](const Config& a,                                                               \
               const Config&                                                                  \
                   b) { return a.field == b.field; }, [](Config & to,                         \
                                                         const Config&                        \
                                                             from) { to.field = from.field; } \
    }

std::vector<Row> tower_serial_motion_capture_rows() {
    return {
        FG_ROW(tower, name, tower.name, Restart),
        FG_ROW(serial, device, serial.device, Restart),
        FG_ROW(serial, baud, serial.baud, Restart),
        FG_ROW(serial, reopen_max_s, serial.reopen_max_s, Restart),
        FG_ROW(motion, stationary_is_moving, motion.stationary_is_moving, Live),
        FG_ROW(motion, heading_tolerance_deg, motion.heading_tolerance_deg, Live),
        FG_ROW(motion, arrival_tolerance_deg, motion.arrival_tolerance_deg, Live),
        FG_ROW(motion, stable_samples, motion.stable_samples, Live),
        FG_ROW(motion, stop_delay_ms, motion.stop_delay_ms, Live),
        FG_ROW(motion, stop_timeout_s, motion.stop_timeout_s, Live),
        FG_ROW(motion, travel, motion.travel, Live),
        FG_ROW(motion, limit_min_deg, motion.limit_min_deg, Live),
        FG_ROW(motion, limit_max_deg, motion.limit_max_deg, Live),
        FG_ROW(motion, reuse_rest, motion.reuse_rest, Live),
        FG_ROW(motion, rest_line_max_age_ms, motion.rest_line_max_age_ms, Live),
        FG_ROW(capture, interval_s, capture.interval_s, Live),
        FG_ROW(capture, settle_frames, capture.settle_frames, Live),
        FG_ROW(capture, trigger_spacing_ms, capture.trigger_spacing_ms, Live),
        FG_ROW(capture, backlog_wait_s, capture.backlog_wait_s, Live),
        // Set on each thread as it starts.
        FG_ROW(capture, realtime_priority, capture.realtime_priority, Restart),
        // The start-up mode: at run time the operator's ControlCode / point decide.
        FG_ROW(capture, control_code, capture.control_code, Restart),
        FG_ROW(capture, target_heading, capture.target_heading, Restart),
    };
}

std::vector<Row> storage_jxl_sweep_health_rows() {
    return {
        FG_ROW(storage, root, storage.root, Restart),
        FG_ROW(storage, queue_depth, storage.queue_depth, Restart),
        FG_ROW(storage, max_total_mb, storage.max_total_mb, Live),
        FG_ROW(storage, min_free_mb, storage.min_free_mb, Live),
        FG_ROW(storage, max_age_days, storage.max_age_days, Live),
        FG_ROW(jxl, distance, jxl.distance, Live),
        FG_ROW(jxl, effort, jxl.effort, Live),
        FG_ROW(jxl, workers, jxl.workers, Restart),
        FG_ROW(jxl, encoder, jxl.encoder, Live),
        FG_ROW(sweep, plan, sweep.plan, Live),
        FG_ROW(sweep, headings, sweep.headings, Live),
        FG_ROW(sweep, start_deg, sweep.start_deg, Live),
        FG_ROW(sweep, step_deg, sweep.step_deg, Live),
        FG_ROW(sweep, count, sweep.count, Live),
        FG_ROW(sweep, dwell_s, sweep.dwell_s, Live),
        FG_ROW(sweep, captures, sweep.captures, Live),
        FG_ROW(sweep, resume_after_s, sweep.resume_after_s, Live),
        FG_ROW(homing, wait_s, homing.wait_s, Restart),
        FG_ROW(health, telemetry_stale_s, health.telemetry_stale_s, Live),
        FG_ROW(health, xerr_max, health.xerr_max, Live),
        FG_ROW(health, clear_samples, health.clear_samples, Live),
        FG_ROW(health, rehome_on_recovery, health.rehome_on_recovery, Live),
        FG_ROW(health, temp_max_c, health.temp_max_c, Live),
        FG_ROW(health, humid_max_pct, health.humid_max_pct, Live),
        FG_ROW(health, fan_max_pwm, health.fan_max_pwm, Live),
    };
}

std::vector<Row> mqtt_sim_live_rows() {
    return {
        FG_ROW(mqtt, uri, mqtt.uris, Restart),
        FG_ROW(mqtt, client_id, mqtt.client_id, Restart),
        FG_ROW(mqtt, username, mqtt.username, Restart),
        FG_ROW(mqtt, password_file, mqtt.password_file, Restart),
        FG_ROW(mqtt, ca_file, mqtt.ca_file, Restart),
        FG_ROW(mqtt, keepalive_s, mqtt.keepalive_s, Restart),
        FG_ROW(mqtt, reconnect_max_s, mqtt.reconnect_max_s, Restart),
        FG_ROW(mqtt, status_interval_s, mqtt.status_interval_s, Live),
        FG_ROW(mqtt, outbox_max, mqtt.outbox_max, Restart),
        FG_ROW(mqtt, outbox_max_bytes, mqtt.outbox_max_bytes, Restart),
        FG_ROW(mqtt, outbox_dir, mqtt.outbox_dir, Restart),
        FG_ROW(mqtt, version, mqtt.version, Restart),
        FG_ROW(mqtt, reconnect_min_s, mqtt.reconnect_min_s, Restart),
        FG_ROW(mqtt, cert_file, mqtt.cert_file, Restart),
        FG_ROW(mqtt, key_file, mqtt.key_file, Restart),
        FG_ROW(mqtt, verify_hostname, mqtt.verify_hostname, Restart),
        FG_ROW(mqtt, command_max_age_s, mqtt.command_max_age_s, Restart),
        FG_ROW(sim, slew_deg_s, sim.slew_deg_s, Restart),
        FG_ROW(sim, accel_deg_s2, sim.accel_deg_s2, Restart),
        FG_ROW(sim, settle_ms, sim.settle_ms, Restart),
        FG_ROW(sim, step_deg, sim.step_deg, Restart),
        FG_ROW(sim, telemetry_hz, sim.telemetry_hz, Restart),
        FG_ROW(sim, smoke_bearing_deg, sim.smoke_bearing_deg, Restart),
        FG_ROW(sim, fov_deg, sim.fov_deg, Restart),
        FG_ROW(sim, frame_cache_mb, sim.frame_cache_mb, Restart),
        FG_ROW(sim, control_fifo, sim.control_fifo, Restart),
        FG_ROW(sim, link, sim.link, Restart),
        FG_ROW(sim, start_heading_deg, sim.start_heading_deg, Restart),
        FG_ROW(clock, earliest, clock.earliest_day, Live),
        FG_ROW(clock, unsynced, clock.unsynced, Live),
        FG_ROW(clock, require_sync, clock.require_sync, Live),
        FG_ROW(metrics, textfile, metrics.textfile, Live),
        FG_ROW(log, level, log.level, Live),
    };
}

// Issue 14: the encoder workers read the preview settings per frame, the control thread
// the QoS per publish, so every [delivery] key applies live.
std::vector<Row> delivery_rows() {
    return {
        FG_ROW(delivery, mode, delivery.mode, Live),
        FG_ROW(delivery, preview_px, delivery.preview_px, Live),
        FG_ROW(delivery, preview_distance, delivery.preview_distance, Live),
        FG_ROW(delivery, preview_qos, delivery.preview_qos, Live),
        FG_ROW(delivery, chunk_kb, delivery.chunk_kb, Live),
        FG_ROW(delivery, max_kbps, delivery.max_kbps, Live),
        // The encoder workers read the panorama settings per saved frame (a changed
        // height starts the laps afresh).
        FG_ROW(delivery, panorama, delivery.panorama, Live),
        FG_ROW(delivery, panorama_height, delivery.panorama_height, Live),
        FG_ROW(delivery, panorama_keep, delivery.panorama_keep, Live),
    };
}

const std::vector<Row>& rows() {
    static const std::vector<Row> table = [] {
        std::vector<Row> all;
        for (auto part : {tower_serial_motion_capture_rows(), storage_jxl_sweep_health_rows(),
                          mqtt_sim_live_rows(), delivery_rows()})
            all.insert(all.end(), part.begin(), part.end());
        return all;
    }();
    return table;
}

#undef FG_ROW

const CameraConfig* find_camera(const Config& c, const std::string& name) {
    const auto it = std::find_if(c.cameras.begin(), c.cameras.end(),
                                 [&](const CameraConfig& cam) { return cam.name == name; });
    return it == c.cameras.end() ? nullptr : &*it;
}

// Cameras by name, running ones first: each added, removed or changed one.
std::vector<std::string> changed_cameras(const Config& a, const Config& b) {
    std::vector<std::string> out;
    for (const auto& cam : a.cameras) {
        const CameraConfig* other = find_camera(b, cam.name);
        if (!other || !(*other == cam)) out.push_back("camera." + cam.name);
    }
    for (const auto& cam : b.cameras)
        if (!find_camera(a, cam.name)) out.push_back("camera." + cam.name);
    return out;
}

}  // namespace

std::optional<ReloadKind> reload_kind(const std::string& id) {
    for (const Row& r : rows())
        if (r.id == id) return r.kind;
    return std::nullopt;
}

ReloadPlan plan_reload(const Config& running, const Config& next) {
    ReloadPlan plan;
    for (const Row& r : rows()) {
        if (r.same(running, next)) continue;
        (r.kind == ReloadKind::Live ? plan.live : plan.restart_needed).push_back(r.id);
    }
    for (auto& cam : changed_cameras(running, next))
        plan.restart_needed.push_back(std::move(cam));
    return plan;
}

Config merge_live(const Config& running, const Config& next) {
    Config merged = next;
    for (const Row& r : rows())
        if (r.kind == ReloadKind::Restart) r.copy(merged, running);
    merged.cameras = running.cameras;
    return merged;
}

}  // namespace fg
