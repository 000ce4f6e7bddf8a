#include "core/frame_queue.hpp"

#include <stdexcept>
#include <utility>

namespace fg {

FrameQueue::FrameQueue(std::size_t depth) : depth_(depth) {
    if (depth < 1) {
        throw std::invalid_argument("frame queue depth must be at least 1, got " +
                                    std::to_string(depth));
    }
}

std::optional<Frame> FrameQueue::push(Frame frame) {
    std::deque<Frame>& q = queues_[frame.camera];
    std::optional<Frame> dropped;
    if (q.size() >= depth_) {
        dropped = std::move(q.front());
        q.pop_front();
        --total_;
        ++dropped_;
    }
    q.push_back(std::move(frame));
    ++total_;
    return dropped;
}

std::optional<Frame> FrameQueue::pop_next() {
    if (total_ == 0) return std::nullopt;
    // Start after the camera served last and wrap around once: map order is the turn order.
    auto start = last_served_ ? queues_.upper_bound(*last_served_) : queues_.begin();
    auto it = start;
    for (std::size_t seen = 0; seen < queues_.size(); ++seen) {
        if (it == queues_.end()) it = queues_.begin();
        if (ready(it->first, it->second)) {
            Frame frame = std::move(it->second.front());
            it->second.pop_front();
            --total_;
            last_served_ = it->first;
            in_progress_.insert(it->first);
            return frame;
        }
        ++it;
    }
    return std::nullopt;  // every camera with frames has one in progress
}

void FrameQueue::finished(const std::string& camera) {
    in_progress_.erase(camera);
}

bool FrameQueue::ready(const std::string& camera, const std::deque<Frame>& queued) const {
    return !queued.empty() && !in_progress_.contains(camera);
}

bool FrameQueue::has_ready() const {
    for (const auto& [camera, q] : queues_) {
        if (ready(camera, q)) return true;
    }
    return false;
}

std::size_t FrameQueue::clear() {
    std::size_t n = total_;
    for (auto& [camera, q] : queues_)
        q.clear();
    total_ = 0;
    return n;
}

std::map<std::string, std::size_t> FrameQueue::depths() const {
    std::map<std::string, std::size_t> out;
    for (const auto& [camera, q] : queues_)
        out[camera] = q.size();
    return out;
}

}  // namespace fg
