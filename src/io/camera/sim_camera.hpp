#pragma once
// Camera backend that renders a SimScene (io/camera/sim_scene.hpp; the app
// wires in the sim library's landscape) at the gimbal's actual heading when
// triggered: the demo's and the tests' camera. With a power switch
// (io/camera/sim_camera_power) it can be switched off and on, as a failing camera.
//
// Threads: one worker thread per camera renders and runs the handlers;
// trigger() and the accessors may be called from any thread and never block
// on rendering. start()/stop() belong to one owner (the control thread) and
// must not be called from inside a handler.
//
// Triggers queue up to kMaxPending; beyond that, and while stopped, a trigger
// is dropped and counted. Settle frames (tag.keep == false) are not rendered:
// the app discards them, so they arrive with their size but no pixels, which
// spares the CPU and the memory for the encoder. A kept frame is rendered into a
// buffer of the camera's PixelPool, which the encoder gives back when it is done.
// Triggers still pending when stop() is called are discarded and counted.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/pixel_pool.hpp"
#include "core/rate_limiter.hpp"
#include "io/camera/camera.hpp"
#include "io/camera/sim_camera_power.hpp"
#include "io/camera/sim_scene.hpp"

namespace fg {

struct SimCameraSettings {
    std::string name;  ///< camera name in paths and CamEvents
    PixelFormat format = PixelFormat::Mono8;
    std::uint32_t width = 1280;             ///< rendered columns, 1..scene->max_side()
    std::uint32_t height = 1024;            ///< rendered rows, 1..scene->max_side()
    Rotation rotate = Rotation::Ccw90;      ///< copied into every Frame
    std::shared_ptr<const SimScene> scene;  ///< what it sees; required, shared by cameras
    /// Its power switch (`camera NAME off|on`, io/camera/sim_camera_power); null: always on.
    std::shared_ptr<const SimCameraPower> power;
};

class SimCamera final : public Camera {
  public:
    static constexpr std::size_t kMaxPending = 16;
    /// How often a camera with a power switch looks at it.
    static constexpr std::chrono::milliseconds kPowerPoll{50};

    struct Stats {
        std::uint64_t frames_delivered = 0;
        std::uint64_t triggers_dropped = 0;    ///< queue full, or not started
        std::uint64_t triggers_discarded = 0;  ///< still pending at stop()
        std::uint64_t frames_failed = 0;       ///< render or handler threw
    };

    /// heading_source: the gimbal's actual current heading in degrees;
    /// thread-safe, called on the camera thread once per kept frame.
    /// Throws std::invalid_argument naming a bad setting.
    SimCamera(SimCameraSettings s, std::function<double()> heading_source);
    ~SimCamera() override;
    SimCamera(const SimCamera&) = delete;
    SimCamera& operator=(const SimCamera&) = delete;

    const std::string& name() const override { return settings_.name; }
    /// Starts the worker, which reports on_state(true, "") from its thread.
    /// Throws std::logic_error when already started (a bug).
    void start(Handlers handlers) override;
    bool trigger(const TriggerTag& tag) override;
    bool online() const override { return online_.load(); }
    /// Joins the worker (after it reports on_state(false, "stopped")); the
    /// frame being rendered, if any, is still delivered. Idempotent.
    void stop() override;

    Stats stats() const;
    /// The frame buffers' reuse (core/pixel_pool): how often a frame cost new memory.
    PixelPool::Stats buffer_stats() const { return pool_->stats(); }

  private:
    void run(std::stop_token stop);
    void deliver(const TriggerTag& tag);
    /// Follows the power switch: reports offline (dropping what is pending) or online
    /// again; worker thread, mutex_ held by the caller's lock, released for the handler.
    void follow_power(std::unique_lock<std::mutex>& lock, bool on);
    Frame make_frame(const TriggerTag& tag) const;

    const SimCameraSettings settings_;
    const std::shared_ptr<PixelPool> pool_ = std::make_shared<PixelPool>(3);  // as AravisCamera
    const std::function<double()> heading_source_;
    Handlers handlers_;  // written before the worker starts, then read only by it
    KeyedRateLimiter failure_log_{std::chrono::minutes(1), 1};  // worker thread only

    mutable std::mutex mutex_;
    std::condition_variable_any wake_;
    std::deque<TriggerTag> pending_;  // guarded by mutex_
    bool accepting_ = false;          // guarded by mutex_

    std::atomic<bool> online_{false};
    std::atomic<std::uint64_t> delivered_{0}, dropped_{0}, discarded_{0}, failed_{0};

    std::jthread worker_;  // last: destroyed (joined) before the members it uses
};

}  // namespace fg
