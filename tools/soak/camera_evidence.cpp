#include "tools/soak/camera_evidence.hpp"

#include "tools/soak/status_fields.hpp"

namespace fg::soak {

namespace {

const nlohmann::json* counters_of(const nlohmann::json& status, const std::string& name) {
    return object_field(object_field(&status, "camera_counters"), name);
}

}  // namespace

std::optional<bool> camera_online(const nlohmann::json& status, const std::string& name) {
    if (!status.is_object()) return std::nullopt;
    const auto all = status.find("cameras_online");
    if (all == status.end() || !all->is_object()) return std::nullopt;
    const auto c = all->find(name);
    if (c == all->end() || !c->is_boolean()) return std::nullopt;
    return c->get<bool>();
}

std::int64_t camera_reopens(const nlohmann::json& status, const std::string& name) {
    return integer_field(counters_of(status, name), "reopens");
}

std::string camera_state_reason(const nlohmann::json& status, const std::string& name) {
    const auto* c = counters_of(status, name);
    if (!c) return {};
    const auto r = c->find("state_reason");
    return r != c->end() && r->is_string() ? r->get<std::string>() : std::string();
}

bool shows_camera_reopened(const nlohmann::json& status, const std::string& name,
                           std::int64_t reopens_before) {
    return camera_online(status, name) == true && camera_reopens(status, name) > reopens_before;
}

}  // namespace fg::soak
