#include "io/camera/aravis_camera.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "io/camera/aravis_session.hpp"
#include "io/thread_name.hpp"

namespace fg {

namespace {
using std::chrono::milliseconds;
constexpr milliseconds kFirstBackoff{200};
}  // namespace

AravisCamera::AravisCamera(CameraConfig config) : config_(std::move(config)) {}

AravisCamera::~AravisCamera() {
    stop();
}

void AravisCamera::start(Handlers handlers) {
    if (worker_.joinable()) throw std::logic_error("AravisCamera::start: already started");
    handlers_ = std::move(handlers);
    {
        std::lock_guard lock(mutex_);
        accepting_ = true;
        reason_ = "opening";
    }
    worker_ = std::jthread([this](std::stop_token stop) { run(std::move(stop)); });
}

bool AravisCamera::trigger(const TriggerTag& tag) {
    {
        std::lock_guard lock(mutex_);
        if (!accepting_ || !online_ || pending_.size() >= kMaxPending) {
            ++dropped_;
            return false;
        }
        pending_.push_back(tag);
    }
    wake_.notify_one();
    return true;
}

void AravisCamera::request_stop() {
    if (!worker_.joinable()) return;
    {
        std::lock_guard lock(mutex_);
        accepting_ = false;
        pending_.clear();
    }
    worker_.request_stop();  // wakes every wait through the stop token
}

void AravisCamera::stop() {
    if (!worker_.joinable()) return;
    request_stop();
    worker_.join();
}

CameraCounters AravisCamera::counters() const {
    CameraCounters c;
    c.frames_delivered = delivered_;
    c.settle_frames = settle_;
    c.triggers_dropped = dropped_;
    c.frame_timeouts = timeouts_;
    c.frames_incomplete = incomplete_;
    c.frame_retries = retries_;
    c.frames_failed = failed_;
    c.reopens = reopens_;
    c.open_failures = open_failures_;
    std::lock_guard lock(mutex_);
    c.state_reason = online_ ? "" : reason_;
    return c;
}

// Aravis's heartbeat thread: flag and wake, nothing else.
void AravisCamera::note_lost() {
    {
        std::lock_guard lock(mutex_);  // so the camera thread's wait cannot miss it
        lost_ = true;
    }
    wake_.notify_one();
}

// Camera thread: state changes go to the handler (which posts to the daemon).
void AravisCamera::set_state(bool online, const std::string& reason) {
    {
        std::lock_guard lock(mutex_);
        const bool changed = online != online_.load() || (!online && reason != reason_);
        reason_ = reason;
        online_ = online;
        if (!online) pending_.clear();
        if (!changed) return;
    }
    if (handlers_.on_state) handlers_.on_state(online, reason);
}

bool AravisCamera::wait_backoff(std::stop_token& stop, milliseconds delay) {
    std::unique_lock lock(mutex_);
    return !wake_.wait_for(lock, stop, delay, [] { return false; }) && !stop.stop_requested();
}

// Camera thread: open, serve, and reopen with backoff until stopped. Nothing escapes
// it: any exception marks the camera offline and is retried like a failed open.
void AravisCamera::run(std::stop_token stop) {
    name_this_thread("fg-cam-" + config_.name);
    if (handlers_.on_thread_start) handlers_.on_thread_start();
    milliseconds backoff = kFirstBackoff;
    const milliseconds cap = ms_from_seconds(config_.reopen_max_s);
    bool was_open = false;
    while (!stop.stop_requested()) {
        Ended end;
        try {
            end = open_and_serve(stop, was_open, backoff);
        } catch (const std::exception& e) {
            end = {"camera " + config_.name + ": unexpected error: " + e.what(), false, false};
        } catch (...) {
            end = {"camera " + config_.name + ": unexpected error (not a std::exception)", false,
                   false};
        }
        if (stop.stop_requested()) break;
        set_state(false, end.why);
        if (end.reopen_now) continue;  // it was serving: try again at once
        if (log_limit_.allow("open", Clock::now()))
            spdlog::warn("{} (retrying; {} similar suppressed)", end.why,
                         log_limit_.take_suppressed("open"));
        // A format or feature the camera lacks will not appear by itself: retry slowly.
        if (!wait_backoff(stop, end.config_fault ? cap : backoff)) break;
        backoff = std::min(cap, backoff * 2);
    }
    online_ = false;
    if (handlers_.on_state) handlers_.on_state(false, "stopped");
}

// Camera thread: one session from open to loss. Throws whatever serving throws.
AravisCamera::Ended AravisCamera::open_and_serve(std::stop_token& stop, bool& was_open,
                                                 milliseconds& backoff) {
    std::unique_ptr<AravisSession> session;
    lost_ = false;
    try {
        session = std::make_unique<AravisSession>(
            config_, [this] { note_lost(); }, pool_, stop);
    } catch (const AravisError& e) {
        ++open_failures_;
        return {e.what(), false, e.config_fault()};
    }
    if (was_open) ++reopens_;
    was_open = true;
    backoff = kFirstBackoff;
    timeouts_in_row_ = 0;
    spdlog::info("camera {}: {} open, {}x{} {}", config_.name, session->description(),
                 config_.width, config_.height,
                 config_.sensor_format.empty()
                     ? (config_.pixel_format == PixelFormat::Mono8 ? "Mono8" : "RGB8")
                     : config_.sensor_format);
    set_state(true, "");
    const std::string why = serve(*session, stop);
    // Lost: the closing control calls would block. Stopping: skip them too, so a camera
    // frozen a moment ago cannot hold up the exit (the next open stops acquisition anyway).
    session->mark_lost();
    return {"camera " + config_.name + " lost: " + why, true, false};
}

std::string AravisCamera::serve(AravisSession& session, std::stop_token& stop) {
    for (;;) {
        TriggerTag tag;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, stop, [&] { return !pending_.empty() || lost_.load(); });
            if (stop.stop_requested()) return "stopped";
            if (lost_) return "control lost (the camera stopped answering)";
            tag = pending_.front();
            pending_.pop_front();
        }
        std::string lost = handle(session, tag, stop);
        if (!lost.empty()) return lost;
    }
}

// Camera thread. Returns a non-empty reason when the camera must be reopened.
std::string AravisCamera::handle(AravisSession& session, const TriggerTag& tag,
                                 std::stop_token& stop) {
    const int attempts = tag.keep ? 1 + config_.frame_retries : 1;
    const milliseconds timeout(config_.frame_timeout_ms);
    std::string problem;
    for (int attempt = 0; attempt < attempts; ++attempt) {
        if (stop.stop_requested()) return "stopped";  // each attempt may wait frame_timeout_ms
        if (attempt > 0) ++retries_;
        AravisSession::Grab g = session.grab(tag.keep, timeout);
        if (stop.stop_requested()) return "stopped";
        if (g.outcome == AravisSession::Outcome::ControlError) return g.problem;
        if (g.outcome == AravisSession::Outcome::Ok) {
            timeouts_in_row_ = 0;
            if (!tag.keep) {
                ++settle_;
                return {};
            }
            Frame f;
            f.camera = config_.name;
            f.format = config_.pixel_format;
            f.width = config_.width;
            f.height = config_.height;
            f.rotate = config_.rotate;
            f.tag = tag;
            f.pixels = std::move(g.pixels);
            if (handlers_.on_frame) handlers_.on_frame(std::move(f));
            ++delivered_;
            return {};
        }
        problem = g.problem;
        if (g.outcome == AravisSession::Outcome::Timeout) {
            ++timeouts_;
            if (++timeouts_in_row_ >= kLostAfterTimeouts)
                return std::to_string(timeouts_in_row_) + " triggers in a row got no frame";
        } else {
            ++incomplete_;
        }
        if (lost_) return "control lost (the camera stopped answering)";
    }
    if (tag.keep) {
        ++failed_;
        if (log_limit_.allow("frame", Clock::now()))
            spdlog::warn(
                "camera {}: cycle {} frame not saved after {} attempt(s): {} ({} similar "
                "suppressed)",
                config_.name, tag.cycle, attempts, problem, log_limit_.take_suppressed("frame"));
        if (handlers_.on_frame_failed) handlers_.on_frame_failed(tag, problem);
    }
    return {};
}

}  // namespace fg
