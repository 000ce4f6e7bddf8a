#include "core/backlog_wait.hpp"

#include <algorithm>

namespace fg {

bool backlog_over_mark(const std::map<std::string, std::size_t>& queued, std::size_t queue_depth) {
    const std::size_t mark = std::min(kBacklogMarkPerCamera, queue_depth > 0 ? queue_depth - 1 : 0);
    return std::any_of(queued.begin(), queued.end(),
                       [mark](const auto& q) { return q.second > mark; });
}

void BacklogWait::set_over(bool over, TimePoint now) {
    over_ = over;
    if (!over) end_wait(now);
}

bool BacklogWait::may_start(TimePoint now) {
    if (!over_ || bound_.count() == 0) return true;
    if (!since_) {
        since_ = now;
        ++waits_;
    }
    if (now - *since_ < bound_) return false;
    ++expired_;
    end_wait(now);
    return true;
}

std::optional<TimePoint> BacklogWait::deadline() const {
    if (!since_) return std::nullopt;
    return *since_ + bound_;
}

Millis BacklogWait::waited(TimePoint now) const {
    if (!since_) return waited_;
    return waited_ + std::chrono::duration_cast<Millis>(now - *since_);
}

void BacklogWait::end_wait(TimePoint now) {
    if (!since_) return;
    waited_ += std::chrono::duration_cast<Millis>(now - *since_);
    since_.reset();
}

}  // namespace fg
