#include "tools/soak/recovery.hpp"

#include <algorithm>

namespace fg::soak {

bool status_is_healthy(const nlohmann::json& s) {
    if (!s.is_object() || !s.value("serial_open", false)) return false;
    if (!s.contains("capture_held") || !s["capture_held"].is_null()) return false;
    const auto cams = s.find("cameras_online");
    if (cams == s.end() || !cams->is_object() || cams->empty()) return false;
    for (const auto& [name, online] : cams->items())
        if (!online.is_boolean() || !online.get<bool>()) return false;
    const auto health = s.find("health");
    if (health == s.end() || !health->is_object()) return false;
    const auto faults = health->find("faults");
    return faults != health->end() && faults->is_array() && faults->empty();
}

std::optional<double> FaultRecord::recovery_s() const {
    if (!recovered()) return std::nullopt;
    return std::max(*to_frame_s, *to_healthy_s);
}

RecoveryWatch::RecoveryWatch(FaultRecord record, double t_s, UnixMs wall_ms)
    : record_(record), cleared_wall_ms_(wall_ms) {
    record_.cleared_s = t_s;
}

void RecoveryWatch::on_event(double t_s, UnixMs trigger_ms) {
    if (t_s < record_.cleared_s) return;  // arrived before the clear: not a recovery
    const double after = t_s - record_.cleared_s;
    if (!record_.to_event_s) record_.to_event_s = after;
    if (!record_.to_frame_s && trigger_ms > cleared_wall_ms_) record_.to_frame_s = after;
}

void RecoveryWatch::on_status(double t_s, bool healthy) {
    if (t_s < record_.cleared_s) return;  // the state from before the clear
    if (healthy && !record_.to_healthy_s) record_.to_healthy_s = t_s - record_.cleared_s;
}

}  // namespace fg::soak
