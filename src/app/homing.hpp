#pragma once
// The endstop-finding sequence (`--init`, the `init` command): sends r, e, q, waits
// (the [homing] wait_s, 60 s by default), then y, ud56, logging every step, and reports
// completion. The daemon holds capture while it runs (DESIGN.md 2.3). A step that
// cannot be sent (the serial port is closed) ends the sequence as `failed` with the
// reason: homing never reports `done` having sent nothing.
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
    std::string result = "never";         ///< never | running | done | cancelled | failed
    std::string error;                    ///< failed: why (the step that was not sent)
};

class Homing {
  public:
    /// send_line returns the error when the line was not sent, nullopt when it was.
    using SendLine = std::function<std::optional<std::string>(const std::string& line)>;
    /// Runs when the sequence ends: an empty error after the last line, else why it failed.
    using Done = std::function<void(const std::string& error)>;

    Homing(boost::asio::io_context& io, std::chrono::milliseconds wait, SendLine send_line);
    /// Starts the sequence (ignored while one runs). Returns the error when the first
    /// steps cannot be sent; `done` has then already run with it.
    std::optional<std::string> start(Done done);
    /// Stops the sequence where it is (shutdown); `done` is not called.
    void cancel();
    /// Called after every step and on completion (to publish Status).
    void set_on_progress(std::function<void()> cb) { on_progress_ = std::move(cb); }

    bool active() const { return progress_.active; }
    const HomingProgress& progress() const { return progress_; }

  private:
    void next();
    void finish(const std::string& error);

    boost::asio::steady_timer timer_;
    std::chrono::milliseconds wait_;
    SendLine send_line_;
    Done done_;
    std::function<void()> on_progress_;
    std::vector<HomingStep> steps_;
    std::size_t index_ = 0;
    HomingProgress progress_;
};

}  // namespace fg
