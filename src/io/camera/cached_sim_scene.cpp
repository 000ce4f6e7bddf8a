#include "io/camera/cached_sim_scene.hpp"

#include <algorithm>
#include <utility>

namespace fg {

CachedSimScene::CachedSimScene(std::shared_ptr<const SimScene> inner, std::size_t max_bytes)
    : inner_(std::move(inner)), max_bytes_(max_bytes) {}

void CachedSimScene::render(double heading_deg, PixelFormat fmt, std::uint32_t w, std::uint32_t h,
                            std::vector<std::uint8_t>& pixels) const {
    const Key key{heading_deg, fmt, w, h};
    if (copy_cached(key, pixels)) return;
    inner_->render(heading_deg, fmt, w, h, pixels);  // throws for a view it cannot draw
    keep(key, pixels);
}

CachedSimScene::Stats CachedSimScene::stats() const {
    std::lock_guard lock(mu_);
    return stats_;
}

bool CachedSimScene::copy_cached(const Key& key, std::vector<std::uint8_t>& pixels) const {
    const auto view = find(key);
    if (!view) return false;
    // Outside the lock: the four cameras of a cycle copy their views at once, on both
    // cores, instead of queueing behind the RGB camera's 15 MB.
    pixels = *view;
    return true;
}

std::shared_ptr<const std::vector<std::uint8_t>> CachedSimScene::find(const Key& key) const {
    std::lock_guard lock(mu_);
    const auto it = index_.find(key);
    if (it == index_.end()) {
        ++stats_.misses;
        return nullptr;
    }
    views_.splice(views_.begin(), views_, it->second);  // now the most recently used
    ++stats_.hits;
    return it->second->pixels;
}

void CachedSimScene::keep(const Key& key, const std::vector<std::uint8_t>& pixels) const {
    if (pixels.size() > max_bytes_) return;
    std::lock_guard lock(mu_);
    if (index_.count(key)) return;  // another camera drew the same view meanwhile
    const auto seen = std::find(missed_.begin(), missed_.end(), key);
    if (seen == missed_.end()) {  // asked for once so far: remember the key only
        missed_.push_front(key);
        if (missed_.size() > kRememberedMisses) missed_.pop_back();
        return;
    }
    missed_.erase(seen);
    while (!views_.empty() && stats_.bytes + pixels.size() > max_bytes_) {
        stats_.bytes -= views_.back().pixels->size();
        index_.erase(views_.back().key);
        views_.pop_back();
    }
    views_.push_front(View{key, std::make_shared<const std::vector<std::uint8_t>>(pixels)});
    index_[key] = views_.begin();
    stats_.bytes += pixels.size();
    stats_.views = views_.size();
}

}  // namespace fg
