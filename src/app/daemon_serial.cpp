// Daemon: the motor controller's serial link, what arrives on it (telemetry, noise) and
// its state. Every method runs on the control thread (SerialLink's handlers).

#include <spdlog/spdlog.h>

#include "app/daemon.hpp"
#include "core/telemetry_codec.hpp"

namespace fg {

void Daemon::on_line(std::string_view line) {
    ++counters_.telemetry_lines;
    const TelemetryParse parsed = parse_telemetry(line);
    if (const auto* bad = std::get_if<TelemetryRejection>(&parsed)) {
        ++counters_.telemetry_rejected;
        if (log_limiter_.allow("telemetry", Clock::now())) {
            spdlog::warn("serial: telemetry line dropped: {} (total dropped: {})", bad->message,
                         counters_.telemetry_rejected);
        }
        return;
    }
    const auto& t = std::get<MotorTelemetry>(parsed);
    telemetry_heading_.store(t.hdg);
    capture_->on_telemetry(t);
}

// Wrong-baud garbage or noise: a line the splitter discarded unread (over 512 bytes).
void Daemon::on_overlong_line() {
    ++counters_.telemetry_lines;
    ++counters_.telemetry_rejected;
    if (log_limiter_.allow("telemetry", Clock::now())) {
        spdlog::warn(
            "serial: telemetry line dropped: longer than 512 bytes, wrong baud rate? (total "
            "dropped: {})",
            counters_.telemetry_rejected);
    }
}

void Daemon::on_serial_state(bool open, const std::string& reason) {
    serial_open_ = open;
    // A reopened port may be a restarted or another controller: prove the rest again.
    if (capture_) capture_->break_rest();
    service_->part_answered("serial");
    if (open) {
        spdlog::info("serial: {} open", serial_device_);
    } else {
        record_error("serial: " + reason);
    }
    publish_status();
}

}  // namespace fg
