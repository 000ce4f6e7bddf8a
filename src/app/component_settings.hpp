#pragma once
// The one place that turns a checked Config into each component's settings
// (the pure ones for the sweep plan, travel and health are in
// core/sweep_plan_config.hpp). Defaults that depend on other keys are decided
// here or in core/config_check, never again in a component.

#include <string>
#include <vector>

#include "core/capture_cycle.hpp"
#include "core/config.hpp"
#include "core/retention_policy.hpp"
#include "io/encoder_pool.hpp"
#include "io/mqtt_link.hpp"
#include "io/preview_encoder.hpp"
#include "io/serial_link.hpp"

namespace fg {

/// [capture], [motion], [sweep]: the capture cycle's timing and plan.
CycleSettings cycle_settings(const Config& c);

/// [serial]; `device` is the configured port or the in-process simulator's pty.
SerialSettings serial_settings(const Config& c, const std::string& device);

/// [storage], [jxl]; `demo_file` non-empty under --demo. workers = 0 stays 0:
/// the pool itself turns it into one per core.
EncoderPoolSettings encoder_pool_settings(const Config& c, const std::string& demo_file);
/// [storage] max_total_mb, min_free_mb, max_age_days in bytes and ms (io/storage_retention).
RetentionLimits retention_limits(const Config& c);
/// [delivery] mode, preview_px, preview_distance (io/preview_encoder).
PreviewSettings preview_settings(const Config& c);

/// [mqtt] and [tower] name: the broker link, its topics and its client id.
MqttSettings mqtt_link_settings(const Config& c);

/// The cameras a run uses: the [camera.NAME] sections, or under --sim with none
/// configured the simulated RGB, ACR and NIR cameras.
std::vector<CameraConfig> cameras_to_run(const Config& c, bool sim);

}  // namespace fg
