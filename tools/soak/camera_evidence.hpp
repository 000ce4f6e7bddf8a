#pragma once
// fg-soak: what the daemon must show in Status of the camera_killed fault (the fake GigE
// camera, `arv-fake-gv-camera-0.8`, SIGKILLed while streaming and started again;
// docs/reliability.md, Soak). Pure: reads one Status.
//
// While it is dead: `cameras_online.NAME` false (with `camera_counters.NAME.state_reason`
// saying why). After the restart: online again with `camera_counters.NAME.reopens` above
// its count from before the fault (the daemon reopened it, no restart of the daemon).
//
// camera_lossy (the camera restarted losing a tenth of its stream packets, the fake's
// `-r 100`): the daemon reopened it, and after that reopen frames arrived incomplete or
// not at all (`frames_incomplete` + `frame_timeouts` above their count at the first
// Status showing the reopen: the timeouts that made the daemon notice the restart do not
// count).
// camera_absent_start (the daemon started while the camera is down): offline after a
// failed open (`open_failures` above 0), with its reason; online after it came, with a
// frame delivered.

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
/// Status `camera_counters.NAME.frames_incomplete` + `.frame_timeouts`; 0 when absent.
std::int64_t camera_frames_lost(const nlohmann::json& status, const std::string& name);
/// Offline after at least one failed open (`camera_counters.NAME.open_failures`).
bool shows_open_failed(const nlohmann::json& status, const std::string& name);
/// Online, with `camera_counters.NAME.frames_delivered` above 0.
bool shows_camera_delivering(const nlohmann::json& status, const std::string& name);

/// camera_lossy: fed each live Status after the lossy restart.
class LossyFramesEvidence {
  public:
    LossyFramesEvidence(std::string name, std::int64_t reopens_before)
        : name_(std::move(name)), reopens_before_(reopens_before) {}
    void on_status(const nlohmann::json& status);
    /// Reopened, and frames lost after the reopen.
    bool complete() const { return at_reopen_ && lost_now_ > lost_at_reopen_; }
    /// "reopened (reopens A -> B); after the reopen: frames_incomplete +N, frame_timeouts
    /// +M" of the latest Status, or "not reopened".
    std::string summary() const;

  private:
    std::string name_;
    std::int64_t reopens_before_;
    std::optional<nlohmann::json> at_reopen_;  ///< the first Status showing the reopen
    std::int64_t lost_at_reopen_ = 0;
    std::int64_t lost_now_ = 0;
    nlohmann::json latest_;
};

}  // namespace fg::soak
