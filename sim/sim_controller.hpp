#pragma once
// The simulated motor controller: a MotorModel behind a pty, speaking the real serial
// protocol (DESIGN.md 2.3), so the daemon's real serial code is what talks to it.
//
// It reads command lines from the pty master and streams one telemetry line
// (format_telemetry + "\r\n") every 1/telemetry_hz seconds from a steady_timer.
//
// Threads: everything (reads, the telemetry timer, the on_command callback, start, stop)
// runs on the given io_context's thread. heading() and the counters may be read from any
// thread (atomics): the simulated cameras read the heading there.
// `unplug on` (control()) removes the serial device as a pulled USB cable does: the pty is
// closed (the kernel removes its /dev/pts node and hangs up the client) and the link is
// deleted; `unplug off` opens a new pty and places the link again at the same path. It
// needs a link path (a re-created pty gets whatever /dev/pts number is free).
// `flood on` streams kFloodLinesPerSecond lines instead of telemetry_hz (from the next tick).
// Destroy it on the io_context's thread or after the io_context stopped running.

#include <array>
#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/config.hpp"
#include "core/line_splitter.hpp"
#include "sim/motor_model.hpp"
#include "sim/pty.hpp"

namespace fg {

class SimController {
  public:
    /// Opens the pty (and the symlink at link_path when given) right away, so
    /// device_path() is valid before start(). Throws std::system_error when it cannot,
    /// std::invalid_argument on bad physics.
    SimController(boost::asio::io_context& io, const Config::Sim& physics, int stationary_is_moving,
                  std::string link_path = {}, double start_heading_deg = 0.0);
    ~SimController();
    SimController(const SimController&) = delete;
    SimController& operator=(const SimController&) = delete;

    /// Starts reading commands and sending telemetry. Call on the io_context's thread
    /// (or before it runs).
    void start();
    /// Stops both; the pty stays open until destruction.
    void stop();

    /// The path a client opens: the symlink if set, else /dev/pts/N (the same across
    /// `unplug`, which needs the symlink).
    const std::string& device_path() const { return device_path_; }
    /// The pty is removed by `unplug on`.
    bool unplugged() const { return !pty_; }
    /// `flood on`: kFloodLinesPerSecond lines. On the io_context's thread.
    bool flooding() const { return model_.faults().flood; }
    /// The exact heading (settling included) as of the latest telemetry tick or command.
    double heading() const { return heading_.load(std::memory_order_relaxed); }

    /// Called with each command line received (after the model applied it), on the
    /// io_context's thread. Set before start().
    void set_on_command(std::function<void(const std::string& line)> cb) {
        on_command_ = std::move(cb);
    }

    /// The mount's travel (continuous by default). Call before start().
    void set_travel(const TravelSettings& travel) { model_.set_travel(travel); }
    /// Applies one fault-injection line (sim/sim_faults.hpp) on the io_context's thread;
    /// returns the error for a line it does not understand (nothing changes then).
    std::optional<std::string> control(std::string_view line);
    /// control(line), logged: "control 'stall on'" (info) or the error (warning). What a
    /// control FIFO's lines go through (firegimbal-sim --control, [sim] control_fifo).
    void control_logged(std::string_view line);

    std::uint64_t telemetry_sent() const { return sent_.load(); }
    /// Telemetry bytes the pty did not take (no client reading, queue full).
    std::uint64_t bytes_dropped() const { return dropped_.load(); }
    std::uint64_t unknown_commands() const { return unknown_.load(); }

  private:
    void read_next();
    void on_read(std::size_t n);
    void schedule_tick();
    void tick();
    /// `unplug on|off`: close the pty (and its link) or open a new one at the same link.
    std::optional<std::string> set_unplugged(bool unplugged);

    std::unique_ptr<Pty> pty_;  ///< null while unplugged
    std::string device_path_;
    MotorModel model_;
    Clock::duration period_;
    Clock::duration flood_period_;  ///< `flood on` (sim_faults.hpp)
    boost::asio::posix::stream_descriptor master_;
    boost::asio::steady_timer tick_timer_;
    boost::asio::steady_timer retry_timer_;
    LineSplitter splitter_;
    std::array<char, 512> buf_{};
    Clock::time_point next_tick_{};
    std::uint64_t ticks_ = 0;
    std::uint64_t generation_ = 0;  ///< bumped per pty: reads of a closed one are stale
    bool running_ = false;
    std::function<void(const std::string&)> on_command_;
    std::atomic<double> heading_{0.0};
    std::atomic<std::uint64_t> sent_{0};
    std::atomic<std::uint64_t> dropped_{0};
    std::atomic<std::uint64_t> unknown_{0};
    /// Handlers hold a weak_ptr to this: a completion queued before destruction then
    /// finds it expired instead of touching a dead object.
    std::shared_ptr<int> alive_ = std::make_shared<int>(0);
};

}  // namespace fg
