#include "core/pixel_pool.hpp"

#include <algorithm>
#include <utility>

namespace fg {

PixelPool::PixelPool(std::size_t max_idle) : max_idle_(max_idle) {
    idle_.reserve(max_idle_);  // give_back() is noexcept: it must not allocate
}

std::vector<std::uint8_t> PixelPool::take_bytes(std::size_t bytes) {
    std::vector<std::uint8_t> v;
    {
        std::lock_guard lock(mu_);
        const auto fits = std::find_if(idle_.begin(), idle_.end(),
                                       [&](const auto& b) { return b.capacity() >= bytes; });
        if (fits != idle_.end()) {
            v = std::move(*fits);
            idle_.erase(fits);
            ++stats_.reused;
        } else {
            ++stats_.allocated;
        }
    }
    // A reused buffer of the same frame size resizes in place: no fill, no allocation.
    v.resize(bytes);
    return v;
}

PixelBuffer PixelPool::take(std::size_t bytes) {
    return adopt(take_bytes(bytes));
}

PixelBuffer PixelPool::adopt(std::vector<std::uint8_t> bytes) {
    return PixelBuffer(std::move(bytes), shared_from_this());
}

void PixelPool::give_back(std::vector<std::uint8_t> bytes) noexcept {
    std::lock_guard lock(mu_);
    if (idle_.size() >= max_idle_) {
        ++stats_.freed;
        return;  // `bytes` is freed as the call ends
    }
    idle_.push_back(std::move(bytes));  // never reallocates: reserved for max_idle_
}

PixelPool::Stats PixelPool::stats() const {
    std::lock_guard lock(mu_);
    Stats s = stats_;
    s.idle = idle_.size();
    return s;
}

}  // namespace fg
