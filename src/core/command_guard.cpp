#include "core/command_guard.hpp"

#include <cmath>

namespace fg {

CommandGuardSettings command_guard_settings(const Config& c) {
    CommandGuardSettings s;
    s.max_age = Millis(std::llround(c.mqtt.command_max_age_s * 1000.0));
    return s;
}

CommandGuard::CommandGuard(CommandGuardSettings settings) : s_(settings) {}

GuardVerdict CommandGuard::check(const CommandId& id, std::optional<UnixMs> ts, TimePoint now,
                                 UnixMs wall_now) {
    forget_before(now - s_.remember_for);
    if (const auto seen = acks_.find(id); seen != acks_.end()) return guard::Repeat{seen->second};
    if (ts && s_.max_age > Millis(0)) {
        const Millis age(wall_now - *ts);
        if (age > s_.max_age) return guard::Expired{age};
    }
    return guard::Run{};
}

void CommandGuard::remember(const CommandId& id, std::string ack, TimePoint now) {
    if (std::holds_alternative<std::monostate>(id)) return;
    forget_before(now - s_.remember_for);
    if (!acks_.emplace(id, std::move(ack)).second) return;  // the first answer stays
    order_.emplace_back(now, id);
    while (acks_.size() > s_.max_remembered) {
        acks_.erase(order_.front().second);
        order_.pop_front();
    }
}

// Answers from before `cutoff` are forgotten: the id may be used afresh.
void CommandGuard::forget_before(TimePoint cutoff) {
    while (!order_.empty() && order_.front().first < cutoff) {
        acks_.erase(order_.front().second);
        order_.pop_front();
    }
}

}  // namespace fg
