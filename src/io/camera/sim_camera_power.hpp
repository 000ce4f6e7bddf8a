#pragma once
// The simulated cameras' power switches: `camera NAME off|on` on the in-process
// simulator's control FIFO ([sim] control_fifo; docs/simulator.md) switches one off, so a
// test or the soak can take a camera away and bring it back as a failed one would go.
// A switched-off sim camera reports itself offline, drops its pending triggers and takes
// no new ones until it is switched on again.
//
// Threads: set()/all_on() on the simulator's thread, on() on every sim camera's worker
// thread: a mutex guards the set.

#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace fg {

class SimCameraPower {
  public:
    void set(const std::string& camera, bool on);
    void all_on();
    bool on(const std::string& camera) const;

  private:
    mutable std::mutex mutex_;
    std::set<std::string> off_;
};

struct CameraPowerLine {
    std::string camera;
    bool on = true;
};

/// nullopt: not a `camera ...` line (someone else's). Otherwise the switch, or the error
/// naming the line and what is allowed (a malformed line, a camera not in `cameras`).
using CameraPowerParse = std::variant<CameraPowerLine, std::string>;
std::optional<CameraPowerParse> parse_camera_power_line(std::string_view line,
                                                        const std::vector<std::string>& cameras);

}  // namespace fg
