#include "app/loop_hang_hook.hpp"

#include <spdlog/spdlog.h>

#include <charconv>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace fg {

std::optional<std::chrono::seconds> parse_hang_seconds(const char* value) {
    if (value == nullptr) return std::nullopt;
    const char* end = value + std::strlen(value);
    long n = 0;
    const auto [ptr, ec] = std::from_chars(value, end, n);
    if (ec != std::errc() || ptr != end || n < 1 || n > 600) return std::nullopt;
    return std::chrono::seconds(n);
}

LoopHangHook::LoopHangHook(boost::asio::io_context& io) {
    const char* value = std::getenv(kHangLoopEnv);
    const auto hang = parse_hang_seconds(value);
    if (value != nullptr && !hang) {
        spdlog::warn("test hook {}='{}' ignored: allowed whole seconds 1..600", kHangLoopEnv,
                     value);
    }
    if (!hang) return;
    hang_ = *hang;
    signals_ = std::make_unique<boost::asio::signal_set>(io, SIGUSR2);
    spdlog::warn("test hook armed ({}): SIGUSR2 blocks the control loop for {} s", kHangLoopEnv,
                 hang_.count());
    wait();
}

LoopHangHook::~LoopHangHook() = default;

void LoopHangHook::stop() {
    if (signals_) signals_->cancel();
}

void LoopHangHook::wait() {
    signals_->async_wait([this](const boost::system::error_code& ec, int) {
        if (ec) return;
        spdlog::warn("test hook: blocking the control loop for {} s", hang_.count());
        std::this_thread::sleep_for(hang_);  // the hang under test: nothing else runs here
        spdlog::warn("test hook: control loop released");
        wait();
    });
}

}  // namespace fg
