#pragma once
// fg-soak: what the daemon must show in Status of the camera_killed fault (the fake GigE
// camera, `arv-fake-gv-camera-0.8`, SIGKILLed while streaming and started again;
// docs/reliability.md, Soak). Pure: reads one Status.
//
// While it is dead: `cameras_online.NAME` false (with `camera_counters.NAME.state_reason`
// saying why). After the restart: online again with `camera_counters.NAME.reopens` above
// its count from before the fault (the daemon reopened it, no restart of the daemon).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace fg::soak {

/// Status `cameras_online.NAME`; nullopt when absent or not a boolean.
std::optional<bool> camera_online(const nlohmann::json& status, const std::string& name);
/// Status `camera_counters.NAME.reopens`; 0 when absent.
std::int64_t camera_reopens(const nlohmann::json& status, const std::string& name);
/// Status `camera_counters.NAME.state_reason`; empty when absent or null.
std::string camera_state_reason(const nlohmann::json& status, const std::string& name);
/// Online again, reopened more often than `reopens_before`.
bool shows_camera_reopened(const nlohmann::json& status, const std::string& name,
                           std::int64_t reopens_before);

}  // namespace fg::soak
