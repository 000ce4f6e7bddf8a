#include "core/image_index.hpp"

#include "core/unannounced_files.hpp"  // saved_file_timestamp

namespace fg {

std::string ImageKey::relative_path() const {
    return camera + "/" + std::to_string(timestamp) + ".jxl";
}

void ImageIndex::add(const ImageKey& key, ImageEntry entry) {
    erase(key);
    total_bytes_ += entry.bytes;
    entries_.emplace(key, entry);
    by_camera_[key.camera].insert(key.timestamp);
}

std::optional<ImageEntry> ImageIndex::erase(const ImageKey& key) {
    const auto it = entries_.find(key);
    if (it == entries_.end()) return std::nullopt;
    const ImageEntry entry = it->second;
    total_bytes_ -= entry.bytes;
    entries_.erase(it);
    auto cam = by_camera_.find(key.camera);
    cam->second.erase(key.timestamp);
    if (cam->second.empty()) by_camera_.erase(cam);
    return entry;
}

void ImageIndex::set_undelivered(const ImageKey& key, bool undelivered) {
    if (const auto it = entries_.find(key); it != entries_.end())
        it->second.undelivered = undelivered;
}

bool ImageIndex::is_newest_of_camera(const ImageKey& key) const {
    const auto cam = by_camera_.find(key.camera);
    return cam == by_camera_.end() || *cam->second.rbegin() <= key.timestamp;
}

std::optional<ImageKey> image_key_of(const std::string& relative_path) {
    const auto slash = relative_path.find('/');
    if (slash == std::string::npos || slash == 0) return std::nullopt;
    const std::string name = relative_path.substr(slash + 1);
    if (name.find('/') != std::string::npos) return std::nullopt;
    const auto ms = saved_file_timestamp(name);
    if (!ms) return std::nullopt;
    return ImageKey{*ms, relative_path.substr(0, slash)};
}

}  // namespace fg
