#include "app/homing.hpp"

#include <spdlog/spdlog.h>

namespace fg {

Homing::Homing(boost::asio::io_context& io, std::chrono::milliseconds wait,
               std::function<void(const std::string& line)> send_line)
    : timer_(io), wait_(wait), send_line_(std::move(send_line)), steps_(homing_sequence()) {}

void Homing::start(std::function<void()> done) {
    done_ = std::move(done);
    index_ = 0;
    spdlog::info("homing: endstop-finding sequence started ({} steps)", steps_.size());
    next();
}

void Homing::cancel() {
    timer_.cancel();
}

void Homing::next() {
    while (index_ < steps_.size()) {
        const HomingStep& step = steps_[index_++];
        spdlog::info("homing: sending '{}'", step.line);
        send_line_(step.line);
        if (step.wait_after) {
            spdlog::info("homing: waiting {} s", std::chrono::duration<double>(wait_).count());
            timer_.expires_after(wait_);
            timer_.async_wait([this](const boost::system::error_code& ec) {
                if (!ec) next();
            });
            return;
        }
    }
    spdlog::info("homing: done");
    if (done_) done_();
}

}  // namespace fg
