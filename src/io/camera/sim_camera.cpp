#include "io/camera/sim_camera.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <utility>

#include "io/thread_name.hpp"

namespace fg {
namespace {

void validate(const SimCameraSettings& s, const std::function<double()>& heading_source) {
    auto fail = [&](const std::string& what) {
        throw std::invalid_argument("sim camera '" + s.name + "': " + what);
    };
    if (s.name.empty()) fail("name is empty");
    if (!s.scene) fail("no scene");
    const std::uint32_t max = s.scene->max_side();
    if (s.width == 0 || s.width > max || s.height == 0 || s.height > max)
        fail("size " + std::to_string(s.width) + "x" + std::to_string(s.height) + ", allowed 1.." +
             std::to_string(max) + " per side");
    if (!heading_source) fail("no heading source");
}

}  // namespace

SimCamera::SimCamera(SimCameraSettings s, std::function<double()> heading_source)
    : settings_((validate(s, heading_source), std::move(s))),
      heading_source_(std::move(heading_source)) {}

SimCamera::~SimCamera() {
    stop();
}

void SimCamera::start(Handlers handlers) {
    if (worker_.joinable()) throw std::logic_error("SimCamera::start: already started");
    handlers_ = std::move(handlers);
    {
        std::lock_guard lock(mutex_);
        accepting_ = true;
    }
    online_ = true;
    worker_ = std::jthread([this](std::stop_token stop) { run(std::move(stop)); });
}

bool SimCamera::trigger(const TriggerTag& tag) {
    {
        std::lock_guard lock(mutex_);
        if (!accepting_ || pending_.size() >= kMaxPending) {
            ++dropped_;
            return false;
        }
        pending_.push_back(tag);
    }
    wake_.notify_one();
    return true;
}

void SimCamera::stop() {
    if (!worker_.joinable()) return;
    online_ = false;
    {
        std::lock_guard lock(mutex_);
        accepting_ = false;
        discarded_ += pending_.size();
        pending_.clear();
    }
    worker_.request_stop();  // wakes the worker's wait through the stop token
    worker_.join();
}

SimCamera::Stats SimCamera::stats() const {
    return {delivered_.load(), dropped_.load(), discarded_.load(), failed_.load()};
}

// Camera thread.
void SimCamera::run(std::stop_token stop) {
    name_this_thread("fg-cam-" + settings_.name);
    if (handlers_.on_thread_start) handlers_.on_thread_start();
    if (handlers_.on_state) handlers_.on_state(true, "");
    bool powered = true;
    const auto power_now = [&] { return !settings_.power || settings_.power->on(settings_.name); };
    for (;;) {
        TriggerTag tag;
        {
            std::unique_lock lock(mutex_);
            const auto ready = [&] { return !pending_.empty() || power_now() != powered; };
            if (settings_.power) {
                // The switch has no event to wait on: look at it every kPowerPoll.
                wake_.wait_for(lock, stop, kPowerPoll, ready);
            } else {
                wake_.wait(lock, stop, ready);
            }
            if (stop.stop_requested()) break;
            if (power_now() != powered) {
                powered = !powered;
                follow_power(lock, powered);
                continue;
            }
            if (pending_.empty()) continue;
            tag = pending_.front();
            pending_.pop_front();
        }
        deliver(tag);
    }
    if (handlers_.on_state) handlers_.on_state(false, "stopped");
}

// Camera thread, mutex_ held.
void SimCamera::follow_power(std::unique_lock<std::mutex>& lock, bool on) {
    accepting_ = on;
    if (!on) {
        dropped_ += pending_.size();
        pending_.clear();
    }
    online_ = on;
    lock.unlock();  // the handler posts to the control thread, which may call trigger()
    spdlog::info("sim camera {}: switched {}", settings_.name, on ? "on" : "off");
    if (handlers_.on_state) handlers_.on_state(on, on ? "" : "switched off (sim control)");
}

// Camera thread. Nothing escapes: a failure is counted and logged (rate-limited).
void SimCamera::deliver(const TriggerTag& tag) {
    try {
        Frame frame = make_frame(tag);
        if (handlers_.on_frame) handlers_.on_frame(std::move(frame));
        ++delivered_;
    } catch (const std::exception& e) {
        ++failed_;
        if (failure_log_.allow("frame", Clock::now()))
            spdlog::warn("sim camera {}: frame for cycle {} failed: {} ({} similar suppressed)",
                         settings_.name, tag.cycle, e.what(),
                         failure_log_.take_suppressed("frame"));
        if (tag.keep && handlers_.on_frame_failed) handlers_.on_frame_failed(tag, e.what());
    }
}

Frame SimCamera::make_frame(const TriggerTag& tag) const {
    Frame f;
    f.camera = settings_.name;
    f.format = settings_.format;
    f.width = settings_.width;
    f.height = settings_.height;
    f.rotate = settings_.rotate;
    f.tag = tag;
    if (tag.keep) {
        // The actual heading now, not the tag's: a camera sees where it points. The
        // renderer sizes the buffer; a reused one of the same size is not reallocated.
        f.pixels = pool_->take(std::size_t{f.width} * f.height *
                               static_cast<std::size_t>(channels(f.format)));
        settings_.scene->render(heading_source_(), f.format, f.width, f.height, f.pixels.bytes());
    }
    return f;
}

}  // namespace fg
