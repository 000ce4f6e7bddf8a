#pragma once
// --init: sends the endstop-finding sequence (r, e, q, wait, y, ud56) with a
// timer for the wait, then reports completion. Capture starts only after.
//
// Threads: runs on the io_context's thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "core/motor_command.hpp"

namespace fg {

class Homing {
  public:
    Homing(boost::asio::io_context& io, std::chrono::milliseconds wait,
           std::function<void(const std::string& line)> send_line);
    void start(std::function<void()> done);
    void cancel();

  private:
    void next();

    boost::asio::steady_timer timer_;
    std::chrono::milliseconds wait_;
    std::function<void(const std::string&)> send_line_;
    std::function<void()> done_;
    std::vector<HomingStep> steps_;
    std::size_t index_ = 0;
};

}  // namespace fg
