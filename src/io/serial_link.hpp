#pragma once
// The motor controller's serial port: Boost.Asio serial_port, async line
// reads, and reopen with backoff when the device disappears or errors.
//
// Threads: every handler runs on the io_context's thread (the control loop);
// the link never blocks it; start/send/stop are called on that thread too (the
// counters and is_open() may be read from any thread).
//
// Lines are delivered without their terminator ("\n" or "\r\n"); empty lines are
// skipped. Each open flushes the input queue (stale bytes from before the open are
// dropped) and discards bytes up to the first '\n', since they may be the tail of a
// line whose head was lost. On a read/write error or EOF the port is closed,
// on_state(false, "read <path>: <errno text>") is called, and the same path is
// reopened after reopen_min, doubling up to reopen_max while it keeps failing (a
// steady_timer, never a blocking sleep). A device missing at start() is handled the
// same way. send() on a closed port sends nothing and returns the error (the caller
// decides: homing fails, `raw` says so, the capture cycle aborts); lines queued but
// not yet written when the port closes are dropped. Both are counted in
// commands_dropped(). Lines longer than 512 bytes (a wrong baud rate, noise) are
// discarded and reported through on_overlong. Each open takes an exclusive flock
// on the port and sets TIOCEXCL (one daemon per port); a port held by another
// process is a failed open ("in use by pid N"), retried like any other.

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace fg {

struct SerialSettings {
    std::string device;  ///< path; /dev/serial/by-id/... links are resolved on each open
    unsigned baud = 115200;
    std::chrono::milliseconds reopen_min{100};
    std::chrono::milliseconds reopen_max{10000};
};

class SerialLink {
  public:
    struct Handlers {
        std::function<void(std::string_view line)> on_line;
        /// open == false carries the reason (ENOENT, EIO, ...); called on every change of
        /// state or reason (not on each failed retry with the same reason).
        std::function<void(bool open, const std::string& reason)> on_state;
        /// One line discarded for being longer than 512 bytes (core/line_splitter.hpp).
        /// May be empty.
        std::function<void()> on_overlong;
    };

    SerialLink(boost::asio::io_context& io, SerialSettings settings, Handlers handlers);
    ~SerialLink();
    SerialLink(const SerialLink&) = delete;
    SerialLink& operator=(const SerialLink&) = delete;

    /// Open now (or keep retrying with backoff) and start reading.
    void start();
    /// Queue one line; "\n" is appended. While the port is closed nothing is queued:
    /// returns the error ("serial /dev/ttyACM0 closed (<why>): 'kd45' not sent") and
    /// counts the line. nullopt: queued for writing.
    [[nodiscard]] std::optional<std::string> send(std::string line);
    void stop();

    bool is_open() const;
    /// Successful opens after the first one (Status serial_reopens).
    std::uint64_t reopen_count() const;
    /// Lines refused by send() while closed, plus queued lines never written because
    /// the port closed (Status serial_commands_dropped).
    std::uint64_t commands_dropped() const;
    /// Lines discarded for being too long, over every open.
    std::uint64_t overlong_lines() const;
    /// Why the last open failed because another process holds the port (its flock, or its
    /// TIOCEXCL); nullopt otherwise. Control thread only. The daemon checks it after its
    /// first open: a second daemon on one port exits 75 (issue 10).
    std::optional<std::string> held_elsewhere() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace fg
