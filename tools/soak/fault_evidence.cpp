#include "tools/soak/fault_evidence.hpp"

#include <string>

namespace fg::soak {

namespace {

const nlohmann::json* broker_of(const nlohmann::json& status) {
    if (!status.is_object()) return nullptr;
    const auto b = status.find("broker");
    return b != status.end() && b->is_object() ? &*b : nullptr;
}

}  // namespace

std::int64_t failed_connects(const nlohmann::json& status) {
    const auto* b = broker_of(status);
    if (!b) return 0;
    const auto n = b->find("failed_connects");
    return n != b->end() && n->is_number_integer() ? n->get<std::int64_t>() : 0;
}

bool shows_refused_login(const nlohmann::json& status, std::int64_t failed_before) {
    const auto* b = broker_of(status);
    if (!b || b->value("connected", false) != true) return false;
    if (failed_connects(status) <= failed_before) return false;
    const auto e = b->find("last_error");
    return e != b->end() && e->is_string() &&
           e->get<std::string>().find("not authorized") != std::string::npos;
}

std::size_t refused_logins(std::string_view daemon_log) {
    constexpr std::string_view kRefused = "not authorized) (attempt ";
    std::size_t n = 0;
    for (auto at = daemon_log.find(kRefused); at != std::string_view::npos;
         at = daemon_log.find(kRefused, at + kRefused.size()))
        ++n;
    return n;
}

bool shows_read_only_hold(const nlohmann::json& status) {
    if (!status.is_object()) return false;
    const auto h = status.find("capture_held");
    return h != status.end() && h->is_string() && h->get<std::string>() == "storage read-only";
}

}  // namespace fg::soak
