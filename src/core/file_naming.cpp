#include "core/file_naming.hpp"

#include <algorithm>

namespace fg {

void FileNamer::seed(const std::string& camera, UnixMs last_ms) {
    auto [it, inserted] = last_.try_emplace(camera, last_ms);
    if (!inserted) it->second = std::max(it->second, last_ms);
}

UnixMs FileNamer::next(const std::string& camera, UnixMs now_ms) {
    auto it = last_.find(camera);
    const UnixMs name = it == last_.end() ? now_ms : std::max(now_ms, it->second + 1);
    last_[camera] = name;
    return name;
}

UnixMs FileNamer::last(const std::string& camera) const {
    const auto it = last_.find(camera);
    return it == last_.end() ? 0 : it->second;
}

}  // namespace fg
