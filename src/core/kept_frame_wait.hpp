#pragma once
// The end of a capture cycle: after the kept trigger the gimbal must not move on until
// every camera that took the trigger has answered (its kept frame arrived, or it gave
// up after its retries, or it went offline), or until a deadline for cameras that never
// answer. Otherwise a camera that re-triggers a missing kept frame would take it after
// the gimbal left, under the heading of the old stop (issue 9 item 6).
//
// Pure: time is passed in. Not thread-safe: CaptureCycle owns it on the control thread.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/time.hpp"

namespace fg {

class KeptFrameWait {
  public:
    /// The kept trigger of `cycle` went out at `now`; wait at most until now + wait.
    void begin(std::uint64_t cycle, TimePoint now, Millis wait);
    /// The cameras that took the kept trigger (until this call nobody is known to be
    /// awaited, so only the deadline can end the wait). Ignored for another cycle.
    void expect(std::uint64_t cycle, const std::vector<std::string>& cameras);
    /// `camera`'s kept frame of `cycle` arrived or failed for good.
    void answered(std::uint64_t cycle, const std::string& camera);
    /// `camera` went offline: its pending triggers are gone, it will not answer.
    void gone(const std::string& camera);
    /// True once every expected camera answered, or at the deadline.
    bool done(TimePoint now) const;
    TimePoint deadline() const { return deadline_; }
    /// Expected cameras that have not answered, by name.
    std::vector<std::string> missing() const { return {awaited_.begin(), awaited_.end()}; }

  private:
    std::uint64_t cycle_ = 0;
    TimePoint deadline_{};
    bool known_ = false;  ///< expect() was called for this cycle
    std::set<std::string> awaited_;
};

}  // namespace fg
