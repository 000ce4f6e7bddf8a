#pragma once
// The endstop-finding sequence (`--init`, the `init` command): sends r, e, q, waits
// (the [homing] wait_s, 60 s by default), then y, ud56, logging every step, and reports
// completion. The daemon holds capture while it runs (DESIGN.md 2.3).
//
// Threads: every method, the timer and both callbacks run on the io_context's thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/motor_command.hpp"
#include "core/time.hpp"

namespace fg {

/// Where the sequence is, for Status.
struct HomingProgress {
    bool active = false;
    std::string step;    ///< the last line sent; empty before the first
    int step_index = 0;  ///< 1-based index of `step`
    int steps = 0;
    std::optional<TimePoint> wait_until;  ///< while waiting after a step
    std::string result = "never";         ///< never | running | done | cancelled
};

class Homing {
  public:
    Homing(boost::asio::io_context& io, std::chrono::milliseconds wait,
           std::function<void(const std::string& line)> send_line);
    /// Starts the sequence; `done` runs after the last line. Ignored while one runs.
    void start(std::function<void()> done);
    /// Stops the sequence where it is (shutdown); `done` is not called.
    void cancel();
    /// Called after every step and on completion (to publish Status).
    void set_on_progress(std::function<void()> cb) { on_progress_ = std::move(cb); }

    bool active() const { return progress_.active; }
    const HomingProgress& progress() const { return progress_; }

  private:
    void next();

    boost::asio::steady_timer timer_;
    std::chrono::milliseconds wait_;
    std::function<void(const std::string&)> send_line_;
    std::function<void()> done_;
    std::function<void()> on_progress_;
    std::vector<HomingStep> steps_;
    std::size_t index_ = 0;
    HomingProgress progress_;
};

}  // namespace fg
