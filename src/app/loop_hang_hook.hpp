#pragma once
// TEST ONLY: a way to hang the control loop on purpose, so a test can show
// that the systemd watchdog pings stop while the loop is stuck (and that
// Paho's own threads keep the broker connection alive meanwhile, which is why
// MQTT Availability alone cannot tell a hung daemon).
//
// Armed only when the environment has FIREGIMBAL_TEST_HANG_LOOP_S=N (N whole
// seconds, 1..600); then SIGUSR2 makes the control loop sleep N s in one
// handler. Without the variable SIGUSR2 is not handled here at all (its default
// action ends the process, as before), so neither the signal alone nor the
// variable alone does anything. An armed hook says so in the log at start-up.
// Never set the variable on a tower.
//
// Threads: the signal handler runs on the io_context's thread (that is the point).

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <memory>
#include <optional>
#include <string_view>

namespace fg {

inline constexpr const char* kHangLoopEnv = "FIREGIMBAL_TEST_HANG_LOOP_S";

/// The hang's length from the variable's value; nullopt for unset, empty or not 1..600.
std::optional<std::chrono::seconds> parse_hang_seconds(const char* value);

class LoopHangHook {
  public:
    /// Reads kHangLoopEnv; does nothing more when it is unset or invalid.
    explicit LoopHangHook(boost::asio::io_context& io);
    ~LoopHangHook();
    bool armed() const { return signals_ != nullptr; }
    /// Stops listening (shutdown).
    void stop();

  private:
    void wait();
    std::unique_ptr<boost::asio::signal_set> signals_;
    std::chrono::seconds hang_{0};
};

}  // namespace fg
