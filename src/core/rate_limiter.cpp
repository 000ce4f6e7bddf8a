#include "core/rate_limiter.hpp"

#include <cassert>

namespace fg {

RateLimiter::RateLimiter(Millis period) : period_(period) {
    assert(period.count() >= 0);
}

bool RateLimiter::allow(TimePoint now) {
    if (!last_allowed_ || now >= *last_allowed_ + period_) {
        last_allowed_ = now;
        return true;
    }
    ++suppressed_;
    return false;
}

std::uint64_t RateLimiter::take_suppressed() {
    const std::uint64_t n = suppressed_;
    suppressed_ = 0;
    return n;
}

KeyedRateLimiter::KeyedRateLimiter(Millis period, std::size_t max_keys)
    : period_(period), max_keys_(max_keys), overflow_(period) {
    assert(max_keys >= 1);
}

bool KeyedRateLimiter::allow(std::string_view key, TimePoint now) {
    // std::string key: heterogeneous lookup in unordered_map needs C++20 hashers
    // that libstdc++ 12 lacks; log-line keys are short.
    auto it = limiters_.find(std::string(key));
    if (it == limiters_.end()) {
        if (limiters_.size() >= max_keys_ && !evict_quiet_key(now)) return overflow_.allow(now);
        it = limiters_.emplace(std::string(key), Entry{RateLimiter(period_), now}).first;
    }
    const bool ok = it->second.limiter.allow(now);
    if (ok) it->second.last_allowed = now;
    return ok;
}

std::uint64_t KeyedRateLimiter::take_suppressed(std::string_view key) {
    auto it = limiters_.find(std::string(key));
    if (it == limiters_.end()) return overflow_.take_suppressed();
    return it->second.limiter.take_suppressed();
}

// A key whose period is over and that swallowed nothing would be allowed next
// time anyway: forgetting it loses nothing. O(max_keys), only when full.
bool KeyedRateLimiter::evict_quiet_key(TimePoint now) {
    for (auto it = limiters_.begin(); it != limiters_.end(); ++it) {
        const Entry& e = it->second;
        if (e.limiter.suppressed() == 0 && now >= e.last_allowed + period_) {
            limiters_.erase(it);
            return true;
        }
    }
    return false;
}

}  // namespace fg
