#include "app/component_settings.hpp"

#include "core/config_check.hpp"
#include "core/kept_frame_wait.hpp"
#include "core/messages.hpp"
#include "core/sweep_plan_config.hpp"

namespace fg {

CycleSettings cycle_settings(const Config& c) {
    CycleSettings s;
    s.interval = ms_from_seconds(c.capture.interval_s);
    s.settle_frames = c.capture.settle_frames;
    s.trigger_spacing = Millis(c.capture.trigger_spacing_ms);
    s.stationary_is_moving = c.motion.stationary_is_moving;
    s.heading_tolerance_deg = c.motion.heading_tolerance_deg;
    s.arrival_tolerance_deg = c.motion.arrival_tolerance_deg;
    s.reuse_rest = c.motion.reuse_rest;
    s.rest_line_max_age = Millis(c.motion.rest_line_max_age_ms);
    s.stable_samples = c.motion.stable_samples;
    s.stop_delay = Millis(c.motion.stop_delay_ms);
    s.stop_timeout = ms_from_seconds(c.motion.stop_timeout_s);
    s.plan = sweep_plan_settings(c);
    s.travel = travel_settings(c);
    s.resume_after = ms_from_seconds(c.sweep.resume_after_s);
    s.kept_frame_wait = kept_frame_wait(c.cameras, c.capture.settle_frames);
    s.backlog_wait = ms_from_seconds(c.capture.backlog_wait_s);
    return s;
}

SerialSettings serial_settings(const Config& c, const std::string& device) {
    SerialSettings s;
    s.device = device;
    s.baud = c.serial.baud;
    s.reopen_max = ms_from_seconds(c.serial.reopen_max_s);
    return s;
}

EncoderPoolSettings encoder_pool_settings(const Config& c, const std::string& demo_file) {
    EncoderPoolSettings s;
    s.root = c.storage.root;
    s.workers = c.jxl.workers;
    s.queue_depth = c.storage.queue_depth;
    s.jxl = JxlSettings{c.jxl.distance, c.jxl.effort,
                        resolve_jxl_encoder(c.jxl.encoder, c.jxl.distance, c.jxl.effort)};
    s.demo_file = demo_file;
    return s;
}

MqttSettings mqtt_link_settings(const Config& c) {
    MqttSettings s;
    s.uris = c.mqtt.uris;
    s.client_id = effective_client_id(c);
    s.username = c.mqtt.username;
    s.password_file = c.mqtt.password_file;
    s.ca_file = c.mqtt.ca_file;
    s.cert_file = c.mqtt.cert_file;
    s.key_file = c.mqtt.key_file;
    s.verify_hostname = c.mqtt.verify_hostname;
    s.mqtt_version = c.mqtt.version;
    s.clean_session = false;  // persistent: the broker keeps our subscriptions while we are away
    s.keepalive_s = c.mqtt.keepalive_s;
    s.reconnect_min = ms_from_seconds(c.mqtt.reconnect_min_s);
    s.reconnect_max = ms_from_seconds(c.mqtt.reconnect_max_s);
    s.availability_topic = topic_for(c.tower.name, "Availability");
    for (const char* leaf : {"ControlCode", "TargetHDG", "Command"})
        s.subscriptions.push_back(topic_for(c.tower.name, leaf));
    return s;
}

std::vector<CameraConfig> cameras_to_run(const Config& c, bool sim) {
    if (!c.cameras.empty() || !sim) return c.cameras;
    std::vector<CameraConfig> v;
    for (const char* name : {"RGB", "ACR", "NIR"})
        v.push_back(default_camera(name));
    return v;
}

PreviewSettings preview_settings(const Config& c) {
    return PreviewSettings{c.delivery.mode == DeliveryMode::Preview,
                           static_cast<std::uint32_t>(c.delivery.preview_px),
                           c.delivery.preview_distance};
}

RetentionLimits retention_limits(const Config& c) {
    constexpr std::uint64_t kMiB = 1024 * 1024;
    return {static_cast<std::uint64_t>(c.storage.max_total_mb) * kMiB,
            static_cast<std::uint64_t>(c.storage.min_free_mb) * kMiB,
            static_cast<std::int64_t>(c.storage.max_age_days) * 24 * 3600 * 1000};
}

}  // namespace fg
