#include "sim/sim_controller.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>

#include <boost/asio/buffer.hpp>
#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "core/telemetry_codec.hpp"

namespace fg {

namespace {

constexpr auto kReadRetry = std::chrono::milliseconds(100);
/// Every Nth telemetry line ends in a bare "\n" instead of "\r\n": the daemon must take both.
constexpr std::uint64_t kBareNewlineEvery = 10;

Clock::duration telemetry_period(double hz) {
    if (!std::isfinite(hz) || hz <= 0.0) {
        throw std::invalid_argument("SimController: telemetry_hz must be > 0, got " +
                                    std::to_string(hz));
    }
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
}

int dup_or_throw(int fd) {
    const int copy = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
    if (copy < 0) throw std::system_error(errno, std::generic_category(), "dup pty master");
    return copy;
}

}  // namespace

SimController::SimController(boost::asio::io_context& io, const Config::Sim& physics,
                             int stationary_is_moving, std::string link_path,
                             double start_heading_deg)
    : pty_(std::make_unique<Pty>(std::move(link_path))),
      device_path_(pty_->device_path()),
      model_(physics, stationary_is_moving, start_heading_deg, Clock::now()),
      period_(telemetry_period(physics.telemetry_hz)),
      flood_period_(telemetry_period(kFloodLinesPerSecond)),
      // The descriptor gets its own copy of the master fd: it closes what it owns, and
      // the Pty keeps the original for write_or_drop().
      master_(io, dup_or_throw(pty_->master_fd())),
      tick_timer_(io),
      retry_timer_(io) {
    heading_.store(model_.heading(Clock::now()));
}

SimController::~SimController() {
    stop();
}

void SimController::start() {
    if (running_) return;
    running_ = true;
    next_tick_ = Clock::now();
    read_next();
    schedule_tick();
}

void SimController::stop() {
    running_ = false;
    tick_timer_.cancel();
    retry_timer_.cancel();
    boost::system::error_code ignored;
    master_.cancel(ignored);
}

void SimController::read_next() {
    // Runs on the io_context's thread, as do the completions below.
    if (!pty_) return;  // unplugged: nothing to read until `unplug off`
    master_.async_read_some(
        boost::asio::buffer(buf_), [this, alive = std::weak_ptr<int>(alive_), gen = generation_](
                                       const boost::system::error_code& ec, std::size_t n) {
            if (alive.expired() || ec == boost::asio::error::operation_aborted || !running_ ||
                gen != generation_) {
                return;
            }
            if (!ec) {
                on_read(n);
                read_next();
                return;
            }
            // The simulator holds the slave open, so this is unexpected: log and retry.
            spdlog::warn("sim: reading the pty master failed: {}; retrying", ec.message());
            retry_timer_.expires_after(kReadRetry);
            retry_timer_.async_wait([this, alive, gen](const boost::system::error_code& wec) {
                if (!alive.expired() && !wec && running_ && gen == generation_) read_next();
            });
        });
}

void SimController::on_read(std::size_t n) {
    const auto now = Clock::now();
    for (const std::string& line : splitter_.feed(std::string_view(buf_.data(), n))) {
        const auto unknown_before = model_.unknown_commands();
        model_.command(line, now);
        if (model_.unknown_commands() != unknown_before) unknown_.fetch_add(1);
        heading_.store(model_.heading(now), std::memory_order_relaxed);
        if (on_command_) on_command_(line);
    }
}

std::optional<std::string> SimController::control(std::string_view line) {
    SimFaults faults = model_.faults();
    if (auto error = apply_fault_line(line, faults)) return error;
    if (faults.unplugged != unplugged()) {
        if (auto error = set_unplugged(faults.unplugged)) return error;
    }
    model_.set_faults(faults, Clock::now());
    return std::nullopt;
}

std::optional<std::string> SimController::set_unplugged(bool unplug) {
    if (!unplug) {
        try {
            pty_ = std::make_unique<Pty>(device_path_);
            master_.assign(dup_or_throw(pty_->master_fd()));
        } catch (const std::system_error& e) {
            pty_.reset();
            return std::string("sim control 'unplug off': cannot re-create the pty: ") + e.what();
        }
        splitter_ = LineSplitter{};  // a new device: no half line from the old one
        if (running_) read_next();
        return std::nullopt;
    }
    if (pty_->link_path().empty())
        return std::string(
            "sim control 'unplug on' refused: the pty has no link path (--link, [sim] link), "
            "so a re-created one could not be found at the same path");
    ++generation_;
    boost::system::error_code ignored;
    master_.close(ignored);  // completes a pending read with operation_aborted
    // Closing the master (and the Pty's own slave) makes the kernel hang up the client's
    // descriptor and remove /dev/pts/N; the Pty removes its link.
    pty_.reset();
    return std::nullopt;
}

void SimController::control_logged(std::string_view line) {
    if (auto error = control(line)) {
        spdlog::warn("{}", *error);
    } else {
        spdlog::info("control '{}'", line);
    }
}

void SimController::schedule_tick() {
    const auto period = model_.faults().flood ? flood_period_ : period_;
    next_tick_ += period;
    const auto now = Clock::now();
    if (next_tick_ < now) next_tick_ = now + period;  // fell behind: skip, do not burst
    tick_timer_.expires_at(next_tick_);
    tick_timer_.async_wait(
        [this, alive = std::weak_ptr<int>(alive_)](const boost::system::error_code& ec) {
            // io_context thread.
            if (alive.expired() || ec || !running_) return;
            tick();
            schedule_tick();
        });
}

void SimController::tick() {
    const auto now = Clock::now();
    model_.advance(now);
    heading_.store(model_.heading(now), std::memory_order_relaxed);
    if (model_.faults().silent || !pty_) return;  // injected: quiet, or no device at all
    const bool bare = ++ticks_ % kBareNewlineEvery == 0;
    const std::string line = model_.faults().garbled
                                 ? garbled_line(ticks_)
                                 : format_telemetry(model_.telemetry(now)) + (bare ? "\n" : "\r\n");
    const std::size_t written = pty_->write_or_drop(line);
    if (written == line.size()) {
        sent_.fetch_add(1);
    } else {
        dropped_.fetch_add(line.size() - written);
    }
}

}  // namespace fg
