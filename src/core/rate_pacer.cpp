#include "core/rate_pacer.hpp"

#include <algorithm>

namespace fg {

void RatePacer::sent(std::uint64_t bytes, TimePoint now) {
    if (rate_ == 0) return;
    const auto cost = std::chrono::duration_cast<TimePoint::duration>(
        std::chrono::duration<double>(static_cast<double>(bytes) / static_cast<double>(rate_)));
    next_ = std::max(next_, now) + cost;
}

}  // namespace fg
