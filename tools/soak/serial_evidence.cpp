#include "tools/soak/serial_evidence.hpp"

#include "tools/soak/status_fields.hpp"

namespace fg::soak {

namespace {

std::optional<std::string> text_of(const nlohmann::json& status, const char* key) {
    const auto v = status.find(key);
    if (v == status.end() || !v->is_string() || v->get<std::string>().empty()) return std::nullopt;
    return v->get<std::string>();
}

}  // namespace

std::int64_t serial_reopens(const nlohmann::json& status) {
    return integer_field(object_field(&status, "counters"), "serial_reopens");
}

bool shows_serial_reopened(const nlohmann::json& status, std::int64_t reopens_before) {
    return status.is_object() && status.value("serial_open", false) == true &&
           serial_reopens(status) > reopens_before;
}

void SerialLossEvidence::on_status(const nlohmann::json& status) {
    if (!status.is_object() || status.value("serial_open", true) != false) return;
    if (!error_) {
        const auto e = text_of(status, "last_error");
        if (e && e->find(device_) != std::string::npos) error_ = e;
    }
    if (!held_) held_ = text_of(status, "capture_held");
}

std::string SerialLossEvidence::summary() const {
    return "last_error " +
           (error_ ? "\"" + *error_ + "\"" : std::string("none naming ") + device_) +
           "; capture_held " + (held_ ? "\"" + *held_ + "\"" : std::string("none"));
}

TelemetryCount telemetry_count(const nlohmann::json& status) {
    const auto* c = object_field(&status, "counters");
    return {integer_field(c, "telemetry_lines"), integer_field(c, "telemetry_rejected")};
}

bool shows_flood(const nlohmann::json& status, const TelemetryCount& before) {
    return telemetry_count(status).lines - before.lines >= kFloodLinesSeen;
}

std::string flood_summary(const TelemetryCount& before, const TelemetryCount& after) {
    return "telemetry_lines +" + std::to_string(after.lines - before.lines) +
           ", telemetry_rejected +" + std::to_string(after.rejected - before.rejected);
}

std::string flood_failure(const TelemetryCount& before, const TelemetryCount& after) {
    const auto lines = after.lines - before.lines;
    const auto rejected = after.rejected - before.rejected;
    if (rejected * 100 <= lines) return {};
    return "telemetry_flood: " + std::to_string(rejected) + " of " + std::to_string(lines) +
           " lines rejected during the flood, more than 1 % (lines merged or split?)";
}

}  // namespace fg::soak
