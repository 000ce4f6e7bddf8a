#include "app/homing.hpp"

#include <spdlog/spdlog.h>

namespace fg {

Homing::Homing(boost::asio::io_context& io, std::chrono::milliseconds wait, SendLine send_line)
    : timer_(io), wait_(wait), send_line_(std::move(send_line)), steps_(homing_sequence()) {
    progress_.steps = static_cast<int>(steps_.size());
}

std::optional<std::string> Homing::start(Done done) {
    if (progress_.active) return std::nullopt;
    done_ = std::move(done);
    index_ = 0;
    progress_ =
        HomingProgress{true, "", 0, static_cast<int>(steps_.size()), std::nullopt, "running", ""};
    spdlog::info("homing: endstop-finding sequence started ({} steps, wait {} s)", steps_.size(),
                 std::chrono::duration<double>(wait_).count());
    next();
    if (progress_.result == "failed") return progress_.error;
    return std::nullopt;
}

void Homing::cancel() {
    timer_.cancel();
    if (!progress_.active) return;
    progress_.active = false;
    progress_.wait_until.reset();
    progress_.result = "cancelled";
    spdlog::info("homing: cancelled after step {}/{}", progress_.step_index, progress_.steps);
}

void Homing::next() {
    progress_.wait_until.reset();
    while (index_ < steps_.size()) {
        const HomingStep& step = steps_[index_++];
        progress_.step = step.line;
        progress_.step_index = static_cast<int>(index_);
        spdlog::info("homing: step {}/{}: sending '{}'", index_, steps_.size(), step.line);
        if (auto error = send_line_(step.line)) {
            return finish("step " + std::to_string(index_) + "/" + std::to_string(steps_.size()) +
                          " failed: " + *error);
        }
        if (step.wait_after && wait_.count() > 0) {
            spdlog::info("homing: waiting {} s", std::chrono::duration<double>(wait_).count());
            progress_.wait_until = Clock::now() + wait_;
            timer_.expires_at(*progress_.wait_until);
            timer_.async_wait([this](const boost::system::error_code& ec) {
                // io_context thread.
                if (!ec && progress_.active) next();
            });
            if (on_progress_) on_progress_();
            return;
        }
    }
    finish("");
}

void Homing::finish(const std::string& error) {
    progress_.active = false;
    progress_.wait_until.reset();
    progress_.result = error.empty() ? "done" : "failed";
    progress_.error = error;
    if (error.empty()) {
        spdlog::info("homing: done");
    } else {
        spdlog::warn("homing: {}", error);
    }
    if (done_) done_(error);  // first: it releases capture, so the Status below shows that
    if (on_progress_) on_progress_();
}

}  // namespace fg
