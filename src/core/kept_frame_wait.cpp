#include "core/kept_frame_wait.hpp"

namespace fg {

void KeptFrameWait::begin(std::uint64_t cycle, TimePoint now, Millis wait) {
    cycle_ = cycle;
    deadline_ = now + wait;
    known_ = false;
    awaited_.clear();
}

void KeptFrameWait::expect(std::uint64_t cycle, const std::vector<std::string>& cameras) {
    if (cycle != cycle_ || known_) return;
    known_ = true;
    awaited_.insert(cameras.begin(), cameras.end());
}

void KeptFrameWait::answered(std::uint64_t cycle, const std::string& camera) {
    if (cycle == cycle_) awaited_.erase(camera);
}

void KeptFrameWait::gone(const std::string& camera) {
    awaited_.erase(camera);
}

bool KeptFrameWait::done(TimePoint now) const {
    return (known_ && awaited_.empty()) || now >= deadline_;
}

}  // namespace fg
