#include "tools/soak/restart_evidence.hpp"

#include <charconv>

#include "tools/soak/fault_evidence.hpp"
#include "tools/soak/status_fields.hpp"

namespace fg::soak {

bool shows_homing_wait(const nlohmann::json& status) {
    const auto* homing = object_field(&status, "homing");
    if (!homing) return false;
    const auto active = homing->find("active");
    const auto until = homing->find("wait_until");
    return active != homing->end() && *active == true && until != homing->end() &&
           !until->is_null();
}

std::size_t homings_cancelled(std::string_view daemon_log) {
    return occurrences(daemon_log, "homing: cancelled");
}

std::size_t images_since(const std::set<std::string>& ids, UnixMs since_ms) {
    std::size_t n = 0;
    for (const auto& id : ids) {
        const auto slash = id.rfind('/');
        const auto dot = id.rfind(".jxl");
        if (slash == std::string::npos || dot == std::string::npos || dot <= slash + 1) continue;
        UnixMs ms = 0;
        const char* first = id.data() + slash + 1;
        const char* last = id.data() + dot;
        const auto [end, ec] = std::from_chars(first, last, ms);
        if (ec == std::errc{} && end == last && ms >= since_ms) ++n;
    }
    return n;
}

}  // namespace fg::soak
