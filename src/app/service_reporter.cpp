#include "app/service_reporter.hpp"

#include <spdlog/spdlog.h>

#include "core/service_status_line.hpp"

namespace fg {

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out;
}

long whole_seconds(Millis d) {
    return static_cast<long>(std::chrono::duration_cast<std::chrono::seconds>(d).count());
}

}  // namespace

ServiceReporter::ServiceReporter(boost::asio::io_context& io, Settings settings, Hooks hooks)
    : settings_(std::move(settings)),
      hooks_(std::move(hooks)),
      ready_timer_(io),
      status_timer_(io),
      watchdog_timer_(io),
      readiness_(settings_.parts, Clock::now(), settings_.ready_patience) {
    if (settings_.enabled && settings_.watchdog_interval) {
        watchdog_.emplace(WatchdogSettings{*settings_.watchdog_interval, settings_.encoder_stall},
                          Clock::now());
    }
}

void ServiceReporter::start() {
    if (!settings_.enabled) return;
    started_ = true;
    if (watchdog_) {
        spdlog::info("systemd: watchdog ping every {} ms (WatchdogSec {} s)",
                     watchdog_->ping_period().count(), whole_seconds(*settings_.watchdog_interval));
        watchdog_tick();  // the first ping at once, then every period
    } else {
        spdlog::info("systemd: notify socket set, no watchdog");
    }
    arm_status_timer();
    maybe_ready();
    if (!readiness_.reported()) arm_ready_timer();
}

void ServiceReporter::part_answered(std::string_view part) {
    if (!settings_.enabled) return;
    readiness_.answered(part);
    maybe_ready();
}

void ServiceReporter::encoder_progress() {
    if (watchdog_) watchdog_->on_encoder_progress(Clock::now());
}

void ServiceReporter::stopping() {
    if (!settings_.enabled || stopping_) return;
    stopping_ = true;
    ready_timer_.cancel();
    status_timer_.cancel();
    watchdog_timer_.cancel();
    send("STOPPING=1\nSTATUS=stopping: finishing the frames being written");
}

// Answers before start() (the serial link reports while it starts) are kept for it.
void ServiceReporter::maybe_ready() {
    if (!started_ || stopping_) return;
    const auto silent = readiness_.take_ready(Clock::now());
    if (!silent) return;
    ready_timer_.cancel();
    if (silent->empty()) {
        spdlog::info("systemd: ready");
    } else {
        spdlog::warn("systemd: ready after {} s without an answer from {}",
                     whole_seconds(settings_.ready_patience), joined(*silent));
    }
    send("READY=1\nSTATUS=" + service_status_line(hooks_.status(), note()));
}

void ServiceReporter::send_status() {
    send("STATUS=" + service_status_line(hooks_.status(), note()));
}

std::string ServiceReporter::note() const {
    if (withheld_) return "watchdog pings withheld: " + *withheld_;
    if (!readiness_.reported()) return "starting";
    return {};
}

void ServiceReporter::arm_ready_timer() {
    const auto deadline = readiness_.deadline();
    if (!deadline) return;
    ready_timer_.expires_at(*deadline);
    ready_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (!ec) maybe_ready();
    });
}

void ServiceReporter::set_status_interval(Millis interval) {
    settings_.status_interval = interval;
    // Re-armed now, so a long old interval does not delay the first line of the new one.
    if (started_ && !stopping_) arm_status_timer();
}

void ServiceReporter::arm_status_timer() {
    status_timer_.expires_after(settings_.status_interval);
    status_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec) return;
        send_status();
        arm_status_timer();
    });
}

void ServiceReporter::arm_watchdog_timer() {
    watchdog_timer_.expires_after(watchdog_->ping_period());
    watchdog_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (!ec) watchdog_tick();
    });
}

// The ping runs here, on the control loop: a loop that does not get here sends none.
void ServiceReporter::watchdog_tick() {
    auto verdict = watchdog_->verdict(hooks_.frames_waiting(), Clock::now());
    if (!verdict) {
        if (withheld_) spdlog::info("watchdog: healthy again, pings resumed");
        withheld_.reset();
        send("WATCHDOG=1");
    } else if (!withheld_) {
        withheld_ = std::move(verdict);
        spdlog::error("watchdog: pings withheld, systemd will restart the daemon: {}", *withheld_);
        send_status();  // says why at once, not at the next status interval
    }
    arm_watchdog_timer();
}

void ServiceReporter::send(const std::string& assignments) {
    const auto error = hooks_.notify(assignments);
    if (error && send_errors_.allow(Clock::now())) spdlog::warn("systemd: {}", *error);
}

}  // namespace fg
