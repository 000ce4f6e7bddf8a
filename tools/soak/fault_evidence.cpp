#include "tools/soak/fault_evidence.hpp"

#include <string>

#include "tools/soak/status_fields.hpp"

namespace fg::soak {

namespace {

const nlohmann::json* broker_of(const nlohmann::json& status) {
    return object_field(&status, "broker");
}

}  // namespace

std::int64_t failed_connects(const nlohmann::json& status) {
    return integer_field(broker_of(status), "failed_connects");
}

bool shows_refused_login(const nlohmann::json& status, std::int64_t failed_before) {
    const auto* b = broker_of(status);
    if (!b || b->value("connected", false) != true) return false;
    if (failed_connects(status) <= failed_before) return false;
    const auto e = b->find("last_error");
    return e != b->end() && e->is_string() &&
           e->get<std::string>().find("not authorized") != std::string::npos;
}

std::size_t occurrences(std::string_view text, std::string_view what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string_view::npos;
         at = text.find(what, at + what.size()))
        ++n;
    return n;
}

std::size_t refused_logins(std::string_view daemon_log) {
    return occurrences(daemon_log, "not authorized) (attempt ");
}

bool shows_read_only_hold(const nlohmann::json& status) {
    if (!status.is_object()) return false;
    const auto h = status.find("capture_held");
    return h != status.end() && h->is_string() && h->get<std::string>() == "storage read-only";
}

}  // namespace fg::soak
