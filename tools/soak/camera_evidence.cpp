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

std::int64_t camera_frames_lost(const nlohmann::json& status, const std::string& name) {
    const auto* c = counters_of(status, name);
    return integer_field(c, "frames_incomplete") + integer_field(c, "frame_timeouts");
}

bool shows_open_failed(const nlohmann::json& status, const std::string& name) {
    return camera_online(status, name) == false &&
           integer_field(counters_of(status, name), "open_failures") > 0;
}

bool shows_camera_delivering(const nlohmann::json& status, const std::string& name) {
    return camera_online(status, name) == true &&
           integer_field(counters_of(status, name), "frames_delivered") > 0;
}

void LossyFramesEvidence::on_status(const nlohmann::json& status) {
    if (!at_reopen_ && camera_reopens(status, name_) > reopens_before_) {
        at_reopen_ = status;
        lost_at_reopen_ = camera_frames_lost(status, name_);
    }
    if (!at_reopen_) return;
    latest_ = status;
    lost_now_ = camera_frames_lost(status, name_);
}

std::string LossyFramesEvidence::summary() const {
    if (!at_reopen_) return "not reopened";
    const auto* then = counters_of(*at_reopen_, name_);
    const auto* now = counters_of(latest_, name_);
    const auto rise = [&](const char* field) {
        return " +" + std::to_string(integer_field(now, field) - integer_field(then, field));
    };
    return "reopened (reopens " + std::to_string(reopens_before_) + " -> " +
           std::to_string(camera_reopens(*at_reopen_, name_)) +
           "); after the reopen: frames_incomplete" + rise("frames_incomplete") +
           ", frame_timeouts" + rise("frame_timeouts") + ", frame_retries" + rise("frame_retries") +
           ", frames_failed" + rise("frames_failed");
}

}  // namespace fg::soak
