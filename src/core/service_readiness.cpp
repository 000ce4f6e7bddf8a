#include "core/service_readiness.hpp"

namespace fg {

ServiceReadiness::ServiceReadiness(std::vector<std::string> parts, TimePoint started,
                                   Millis patience)
    : waiting_(parts.begin(), parts.end()), deadline_(started + patience) {}

void ServiceReadiness::answered(std::string_view part) {
    if (const auto it = waiting_.find(part); it != waiting_.end()) waiting_.erase(it);
}

std::optional<std::vector<std::string>> ServiceReadiness::take_ready(TimePoint now) {
    if (reported_ || (!waiting_.empty() && now < deadline_)) return std::nullopt;
    reported_ = true;
    return std::vector<std::string>(waiting_.begin(), waiting_.end());
}

std::optional<TimePoint> ServiceReadiness::deadline() const {
    if (reported_) return std::nullopt;
    return deadline_;
}

}  // namespace fg
