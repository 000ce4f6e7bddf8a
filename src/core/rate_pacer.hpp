#pragma once
// Paces a stream of messages to a byte rate ([delivery] max_kbps): after a message of n
// bytes the next may go n / rate later. The debt is carried, not forgiven, so over any
// span of many messages the rate holds exactly; there is no burst allowance beyond the
// one message that may go the moment the link is idle (a link that was idle has nothing
// to catch up on: sending faster afterwards would break the cap the operator set for the
// slow link). Pure: time is passed in.

#include <cstdint>

#include "core/time.hpp"

namespace fg {

class RatePacer {
  public:
    /// 0: no cap (every message may go at once).
    explicit RatePacer(std::uint64_t bytes_per_second = 0) : rate_(bytes_per_second) {}

    void set_rate(std::uint64_t bytes_per_second) { rate_ = bytes_per_second; }
    std::uint64_t rate() const { return rate_; }
    /// When the next message may go (<= now: at once).
    TimePoint next_at() const { return next_; }
    bool ready(TimePoint now) const { return rate_ == 0 || now >= next_; }
    /// A message of `bytes` went at `now`.
    void sent(std::uint64_t bytes, TimePoint now);

  private:
    std::uint64_t rate_;
    TimePoint next_{};
};

}  // namespace fg
