#pragma once
// Rate limits for the log lines of repeating run-time faults (DESIGN.md error
// policy: one rate-limited log line per fault, the daemon keeps going).
//
//   if (limiter.allow(now)) log("serial: {} ({} similar suppressed)", what,
//   limiter.take_suppressed());
//
// Pure: time is passed in. Not thread-safe: one owner (the control thread).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/time.hpp"

namespace fg {

class RateLimiter {
  public:
    /// At most one allowed occurrence per `period` (>= 0; 0 allows every one).
    explicit RateLimiter(Millis period);

    /// True when this occurrence should be logged: the first one, and then the
    /// first one at least `period` after the last allowed one. Others are counted.
    bool allow(TimePoint now);
    /// How many occurrences were swallowed since the last take_suppressed().
    std::uint64_t suppressed() const { return suppressed_; }
    /// Returns suppressed() and resets it to 0.
    std::uint64_t take_suppressed();

  private:
    Millis period_;
    std::optional<TimePoint> last_allowed_;
    std::uint64_t suppressed_ = 0;
};

/// One RateLimiter per key (a fault kind, a camera name, ...), holding at most
/// `max_keys` keys. When full, a new key takes the place of a quiet one (its
/// period over, nothing suppressed); failing that, every key that finds no place
/// shares one overflow limiter, so a flood of distinct keys stays rate-limited.
class KeyedRateLimiter {
  public:
    KeyedRateLimiter(Millis period, std::size_t max_keys);

    bool allow(std::string_view key, TimePoint now);
    /// The key's suppressed count, reset; for a key without a place, the overflow's.
    std::uint64_t take_suppressed(std::string_view key);

    std::size_t size() const { return limiters_.size(); }  ///< keys with a place

  private:
    struct Entry {
        RateLimiter limiter;
        TimePoint last_allowed;
    };
    bool evict_quiet_key(TimePoint now);

    Millis period_;
    std::size_t max_keys_;
    std::unordered_map<std::string, Entry> limiters_;
    RateLimiter overflow_;
};

}  // namespace fg
