#pragma once
// Back-pressure from the encoder pool to the capture cycle (issue 12 item 1). When the
// encoders are the bottleneck, a cycle that starts anyway only makes frames the full
// queues will drop; so a due cycle waits while the backlog is over its mark, up to a
// bound (a stuck or very slow encoder must not stop capture for good: after the bound
// the cycle starts and drop-oldest is the safety net, counted as it always was).
//
// The mark is per camera: one frame queued (not yet taken by a worker) per camera. A
// cycle adds one kept frame per camera, so with the mark the queues never hold more
// than two, while each worker still has a frame waiting when it finishes one (the
// next cycle's move and settle overlap the encodes). One slow camera over its mark
// delays every camera's next cycle, but never by more than the bound.
//
// Pure: time is passed in. Not thread-safe: CaptureCycle owns it on the control thread.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/time.hpp"

namespace fg {

/// Frames queued per camera (not yet being encoded) above which the next cycle waits.
inline constexpr std::size_t kBacklogMarkPerCamera = 1;

/// True when any camera's queue is over the mark: kBacklogMarkPerCamera, or less when
/// the queue holds fewer than mark + 1 frames (`queue_depth`), so the next cycle's
/// frame always fits.
bool backlog_over_mark(const std::map<std::string, std::size_t>& queued, std::size_t queue_depth);

class BacklogWait {
  public:
    /// `bound` 0: never wait (back-pressure off).
    explicit BacklogWait(Millis bound) : bound_(bound) {}

    /// The encoder backlog went over its mark (true) or back under it (false).
    void set_over(bool over, TimePoint now);
    /// A cycle is due at `now`: whether it may start. False while the backlog is over
    /// its mark and the wait, counted from the first refusal, is shorter than the bound.
    bool may_start(TimePoint now);
    /// No cycle is due (paused, held, interval not over): a wait in progress ends.
    void not_due(TimePoint now) { end_wait(now); }
    /// While a due cycle waits: when the bound ends it; nullopt otherwise.
    std::optional<TimePoint> deadline() const;

    bool over() const { return over_; }
    /// Cycles that had to wait, and of those the ones the bound let go anyway.
    std::uint64_t waits() const { return waits_; }
    std::uint64_t waits_expired() const { return expired_; }
    /// Time due cycles spent waiting, the current wait included.
    Millis waited(TimePoint now) const;

  private:
    void end_wait(TimePoint now);

    Millis bound_;
    bool over_ = false;
    std::optional<TimePoint> since_;  ///< a due cycle has waited since then
    std::uint64_t waits_ = 0;
    std::uint64_t expired_ = 0;
    Millis waited_{0};
};

}  // namespace fg
