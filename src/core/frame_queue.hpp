#pragma once
// Bounded per-camera frame queues, served round robin (DESIGN.md 2.4).
//
// Each camera has its own queue of at most `depth` frames. When a camera's queue is full, the
// oldest frame of THAT camera is dropped and counted, so a camera that floods the encoders
// only loses its own frames. pop_next() serves the cameras in turn (the camera after the one
// served last that has a frame), so one busy camera cannot starve the others.
//
// One frame per camera at a time: pop_next() skips a camera whose last frame is still being
// encoded and saved (until finished(camera)). A camera's files are then renamed into place
// and announced in the order of their names, which the start-up reconcile relies on (it
// announces only files newer than the newest announced one, core/unannounced_files.hpp):
// two workers finishing one camera's frames out of order, and a crash between the two
// CamEvents, would leave the older file announced never.
//
// Pure logic, no locks: the encoder pool guards it with its mutex. Not thread-safe.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/frame.hpp"

namespace fg {

class FrameQueue {
  public:
    /// Throws std::invalid_argument when depth < 1 (config validation should prevent it).
    explicit FrameQueue(std::size_t depth);

    /// Appends to the frame's camera queue; returns the frame dropped to make room, if any.
    std::optional<Frame> push(Frame frame);
    /// The next frame in round-robin order across the cameras with no frame in progress;
    /// nullopt when there is none. The frame's camera is in progress until finished().
    std::optional<Frame> pop_next();
    /// The camera's frame from pop_next() is saved (or failed): its next one may be taken.
    void finished(const std::string& camera);
    /// pop_next() would return a frame.
    bool has_ready() const;
    /// Drops every queued frame (shutdown); returns how many there were. Not counted as dropped.
    std::size_t clear();

    bool empty() const { return total_ == 0; }
    std::size_t size() const { return total_; }
    std::size_t depth() const { return depth_; }
    /// Frames dropped because their camera's queue was full, since construction.
    std::uint64_t dropped() const { return dropped_; }
    /// Queued frames per camera; a camera seen once stays listed (with 0) so Status is stable.
    std::map<std::string, std::size_t> depths() const;

  private:
    /// The camera has a frame queued and none in progress: pop_next() may take it.
    bool ready(const std::string& camera, const std::deque<Frame>& queued) const;

    std::size_t depth_;
    std::size_t total_ = 0;
    std::uint64_t dropped_ = 0;
    std::map<std::string, std::deque<Frame>> queues_;
    std::optional<std::string> last_served_;
    std::set<std::string> in_progress_;
};

}  // namespace fg
