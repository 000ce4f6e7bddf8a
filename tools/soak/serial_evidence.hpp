#pragma once
// fg-soak: what the daemon must show in Status of the serial_removed fault (the serial
// device removed and re-created: `unplug on|off` on the in-process simulator's control
// FIFO, docs/reliability.md, Soak). Pure: fed each live Status, says what it saw.
//
// While the device is gone: a Status with `serial_open` false whose `last_error` names the
// device (the daemon's "serial: read <device>: ..." or "serial: open <device>: ...", or a
// cycle's "... serial <device> closed ..."), and a Status with `serial_open` false and
// capture held (`capture_held` set: the telemetry went stale, so no image is taken at an
// unknown heading). The two need not be one Status: a cycle the hold aborts writes its own
// `last_error` a moment later.
// After it is back: `serial_open` true and `counters.serial_reopens` above its count from
// before the fault (the daemon reopened the same path, not a restart of the daemon).
//
// telemetry_flood (`flood on`: 1000 lines/s): `counters.telemetry_lines` rising by at
// least kFloodLinesSeen while it lasts, and at most 1 % of those lines rejected
// (`counters.telemetry_rejected`): a full pty queue may tear a few, as a real UART loses
// bytes, but a reader that merged or split lines would reject far more.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace fg::soak {

/// Status `counters.serial_reopens`; 0 when absent (before the first Status).
std::int64_t serial_reopens(const nlohmann::json& status);
/// The device is open again and was reopened more often than `reopens_before`.
bool shows_serial_reopened(const nlohmann::json& status, std::int64_t reopens_before);

/// More lines than 20 lines/s (the normal rate) could bring during a flood's hold.
inline constexpr std::int64_t kFloodLinesSeen = 500;

/// Status `counters.telemetry_lines` and `counters.telemetry_rejected`; 0 when absent.
struct TelemetryCount {
    std::int64_t lines = 0;
    std::int64_t rejected = 0;
};
TelemetryCount telemetry_count(const nlohmann::json& status);
/// At least kFloodLinesSeen lines more than `before`.
bool shows_flood(const nlohmann::json& status, const TelemetryCount& before);
/// "telemetry_lines +N, telemetry_rejected +M" from `before` to `after`.
std::string flood_summary(const TelemetryCount& before, const TelemetryCount& after);
/// Empty when the lines rejected since `before` are at most 1 % of the lines since; else
/// why not, with both counts.
std::string flood_failure(const TelemetryCount& before, const TelemetryCount& after);

class SerialLossEvidence {
  public:
    explicit SerialLossEvidence(std::string device) : device_(std::move(device)) {}
    /// A live Status while the device is gone.
    void on_status(const nlohmann::json& status);
    /// Both seen: the error naming the device, and capture held with the port closed.
    bool complete() const { return error_ && held_; }
    /// "last_error \"...\"; capture_held \"...\"" of what was seen, "none" parts missing.
    std::string summary() const;

  private:
    std::string device_;
    std::optional<std::string> error_;  ///< the first last_error naming the device
    std::optional<std::string> held_;   ///< the first capture_held with the port closed
};

}  // namespace fg::soak
