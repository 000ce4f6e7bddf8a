#include "core/pending_files.hpp"

namespace fg {

bool PendingFiles::hold(const std::string& file) {
    return ++holds_[file] == 1;
}

bool PendingFiles::release(const std::string& file) {
    const auto it = holds_.find(file);
    if (it == holds_.end()) return false;
    if (--it->second > 0) return false;
    holds_.erase(it);
    return true;
}

}  // namespace fg
