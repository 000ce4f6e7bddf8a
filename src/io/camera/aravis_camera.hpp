#pragma once
// The Aravis backend (GigE Vision / USB3 Vision cameras through GenICam).
//
// Threads: one camera thread per AravisCamera opens, configures and triggers
// the camera and runs the handlers; it is the only thread that makes Aravis
// control calls, so a camera that stops answering (control calls then block
// ~2.5 s each) never stalls the daemon's control loop or the other cameras.
// Aravis's own threads only fill buffers (stream thread) and report
// `control-lost` (heartbeat thread), which sets a flag and wakes the camera
// thread. trigger(), online() and counters() may be called from any thread;
// start()/stop() belong to one owner and must not be called from a handler.
//
// Triggers are queued (kMaxPending) and served in order: software trigger,
// wait up to frame_timeout_ms for the frame, check it. A missing or
// incomplete kept frame is re-triggered up to frame_retries times, then
// counted as failed and never delivered. Settle frames (tag.keep == false)
// are checked and counted but not delivered: their buffer goes straight back
// to the stream. A camera that is absent, or lost (control-lost, a failed
// control call, or kLostAfterTimeouts timeouts in a row), is reported
// offline and reopened with exponential backoff up to reopen_max_s. So is one
// whose thread meets any exception (a handler, an allocation): nothing escapes the
// camera thread. A kept frame given up is reported through on_frame_failed.

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/config.hpp"
#include "core/pixel_pool.hpp"
#include "core/rate_limiter.hpp"
#include "io/camera/camera.hpp"

namespace fg {

class AravisSession;

class AravisCamera final : public Camera {
  public:
    static constexpr std::size_t kMaxPending = 16;
    static constexpr int kLostAfterTimeouts = 3;

    /// Keeps a copy of the camera's configuration; opens nothing until start().
    explicit AravisCamera(CameraConfig config);
    ~AravisCamera() override;
    AravisCamera(const AravisCamera&) = delete;
    AravisCamera& operator=(const AravisCamera&) = delete;

    const std::string& name() const override { return config_.name; }
    /// Starts the camera thread, which opens the camera (retrying with backoff)
    /// and reports on_state(true, "") once it is configured and streaming.
    void start(Handlers handlers) override;
    bool trigger(const TriggerTag& tag) override;
    bool online() const override { return online_.load(); }
    /// Asks the camera thread to stop without waiting (stop several in parallel).
    void request_stop() override;
    /// request_stop(), then joins the camera thread: every wait ends at the stop token,
    /// so this waits for at most the control call in progress and the closing calls
    /// (each <= ~2.5 s on a camera that stopped answering).
    void stop() override;
    CameraCounters counters() const override;
    /// The frame buffers' reuse (core/pixel_pool): how often a frame cost new memory.
    PixelPool::Stats buffer_stats() const { return pool_->stats(); }

  private:
    /// How one session ended: why, and whether to reopen at once (it was serving) or
    /// after the backoff (it did not open).
    struct Ended {
        std::string why;
        bool reopen_now = false;
        bool config_fault = false;
    };
    void run(std::stop_token stop);
    Ended open_and_serve(std::stop_token& stop, bool& was_open, std::chrono::milliseconds& backoff);
    /// Serves triggers until the camera is lost or stop is requested; returns why it ended.
    std::string serve(AravisSession& session, std::stop_token& stop);
    /// One trigger with its retries; returns a reason when the camera is lost or stopping.
    std::string handle(AravisSession& session, const TriggerTag& tag, std::stop_token& stop);
    void set_state(bool online, const std::string& reason);
    bool wait_backoff(std::stop_token& stop, std::chrono::milliseconds delay);
    void note_lost();

    const CameraConfig config_;
    // Spare frame buffers, shared with each session and the frames in flight. Up to three
    // spares: a steady stream of frames reuses memory, a drained burst is not kept.
    const std::shared_ptr<PixelPool> pool_ = std::make_shared<PixelPool>(3);
    Handlers handlers_;  // written before the thread starts, then read only by it
    KeyedRateLimiter log_limit_{std::chrono::minutes(1), 2};  // camera thread only
    int timeouts_in_row_ = 0;                                 // camera thread only

    mutable std::mutex mutex_;
    std::condition_variable_any wake_;
    std::deque<TriggerTag> pending_;  // guarded by mutex_
    bool accepting_ = false;          // guarded by mutex_
    std::string reason_;              // guarded by mutex_
    std::atomic<bool> lost_{false};   // set by Aravis's heartbeat thread
    std::atomic<bool> online_{false};
    std::atomic<std::uint64_t> delivered_{0}, settle_{0}, dropped_{0}, timeouts_{0}, incomplete_{0},
        retries_{0}, failed_{0}, reopens_{0}, open_failures_{0};

    std::jthread worker_;  // last: joined before the members it uses go
};

}  // namespace fg
