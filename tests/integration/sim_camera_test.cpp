#include "io/camera/sim_camera.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/rendered_scene.hpp"
#include "tests/support/frames.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
constexpr auto kTimeout = 10s;

SimCameraSettings small_settings(PixelFormat fmt = PixelFormat::RGB8) {
    SimCameraSettings s;
    s.name = "NIR";
    s.format = fmt;
    s.width = 64;
    s.height = 48;
    s.rotate = Rotation::None;
    s.scene = std::make_shared<RenderedScene>(SceneParams{});
    return s;
}

TriggerTag tag(std::uint64_t cycle, int index, bool keep) {
    return test::trigger_tag(cycle, index, keep, 10.0 * index + 0.5, 1765572000000 + index);
}

/// Collects what the camera thread hands over; the test thread waits on it.
class Recorder {
  public:
    Camera::Handlers handlers() {
        return {[this](Frame f) { on_frame(std::move(f)); },
                [this](bool online, const std::string& reason) {
                    std::lock_guard lock(m_);
                    states_.push_back({online, reason, std::this_thread::get_id()});
                    cv_.notify_all();
                },
                {},
                {}};
    }
    bool wait_frames(std::size_t n) {
        std::unique_lock lock(m_);
        return cv_.wait_for(lock, kTimeout, [&] { return frames_.size() >= n; });
    }
    bool wait_states(std::size_t n) {
        std::unique_lock lock(m_);
        return cv_.wait_for(lock, kTimeout, [&] { return states_.size() >= n; });
    }
    /// Gives the newest frame's pixels back, as the encoder does after saving it.
    void release_last_pixels() {
        std::lock_guard lock(m_);
        frames_.back().pixels.release();
    }
    /// The first frame's handler blocks until release(): holds the worker busy.
    void hold_first_frame() { hold_ = true; }
    bool wait_held() {
        std::unique_lock lock(m_);
        return cv_.wait_for(lock, kTimeout, [&] { return held_; });
    }
    void release() {
        std::lock_guard lock(m_);
        hold_ = false;
        cv_.notify_all();
    }
    /// Set once stop() has returned: a handler running after that is a bug.
    std::atomic<bool> stopped{false};
    std::atomic<int> late_calls{0};

    struct State {
        bool online;
        std::string reason;
        std::thread::id thread;
    };
    std::vector<Frame> frames_;
    std::vector<std::thread::id> frame_threads_;
    std::vector<State> states_;

  private:
    void on_frame(Frame f) {
        if (stopped) ++late_calls;
        std::unique_lock lock(m_);
        frames_.push_back(std::move(f));
        frame_threads_.push_back(std::this_thread::get_id());
        if (frames_.size() == 1 && hold_) {
            held_ = true;
            cv_.notify_all();
            cv_.wait_for(lock, kTimeout, [&] { return !hold_; });
        }
        cv_.notify_all();
    }
    std::mutex m_;
    std::condition_variable cv_;
    bool hold_ = false;
    bool held_ = false;
};

/// Waits for a condition the camera exposes only as a counter.
bool eventually(const std::function<bool()>& done) {
    auto deadline = std::chrono::steady_clock::now() + kTimeout;
    while (!done()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::yield();
    }
    return true;
}

TEST(SimCamera, StartReportsOnlineFromTheCameraThread) {
    SimCamera cam(small_settings(), [] { return 0.0; });
    Recorder rec;
    EXPECT_FALSE(cam.online());
    cam.start(rec.handlers());
    EXPECT_TRUE(cam.online());
    ASSERT_TRUE(rec.wait_states(1));
    EXPECT_TRUE(rec.states_[0].online);
    EXPECT_EQ(rec.states_[0].reason, "");
    EXPECT_NE(rec.states_[0].thread, std::this_thread::get_id());
    cam.stop();
    EXPECT_FALSE(cam.online());
    ASSERT_EQ(rec.states_.size(), 2u);  // reported before stop() returned
    EXPECT_FALSE(rec.states_[1].online);
    EXPECT_EQ(rec.states_[1].reason, "stopped");
}

TEST(SimCamera, DeliversOneFramePerTriggerInOrderWithTheTagUnchanged) {
    SimCamera cam(small_settings(), [] { return 45.0; });
    Recorder rec;
    cam.start(rec.handlers());
    std::vector<TriggerTag> sent;
    for (int i = 0; i < 6; ++i)
        sent.push_back(tag(17, i, i == 5));
    for (const auto& t : sent)
        cam.trigger(t);
    ASSERT_TRUE(rec.wait_frames(sent.size()));
    cam.stop();
    ASSERT_EQ(rec.frames_.size(), sent.size());
    EXPECT_EQ(cam.stats().frames_delivered, sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
        const Frame& f = rec.frames_[i];
        EXPECT_EQ(f.tag.cycle, sent[i].cycle);
        EXPECT_EQ(f.tag.index, sent[i].index);
        EXPECT_EQ(f.tag.keep, sent[i].keep);
        EXPECT_EQ(f.tag.heading_deg, sent[i].heading_deg);
        EXPECT_EQ(f.tag.unix_ms, sent[i].unix_ms);
        EXPECT_EQ(f.camera, "NIR");
        EXPECT_EQ(f.format, PixelFormat::RGB8);
        EXPECT_EQ(f.width, 64u);
        EXPECT_EQ(f.height, 48u);
        EXPECT_EQ(f.rotate, Rotation::None);
        EXPECT_EQ(f.pixels.size(), f.tag.keep ? 64u * 48u * 3u : 0u) << "settle frames: no pixels";
        EXPECT_NE(rec.frame_threads_[i], std::this_thread::get_id());
    }
}

TEST(SimCamera, KeptFrameShowsTheSceneAtTheActualHeading) {
    std::atomic<double> heading{200.0};
    auto settings = small_settings(PixelFormat::Mono8);
    SceneParams scene;
    scene.smoke_bearing_deg = 205.0;
    settings.scene = std::make_shared<RenderedScene>(scene);
    SimCamera cam(settings, [&] { return heading.load(); });
    Recorder rec;
    cam.start(rec.handlers());
    cam.trigger(tag(1, 0, false));
    cam.trigger(tag(1, 1, true));  // its tag says 10.5°, the gimbal is at 200°
    ASSERT_TRUE(rec.wait_frames(2));
    cam.stop();
    std::vector<std::uint8_t> expected;
    render_scene(scene, 200.0, PixelFormat::Mono8, 64, 48, expected);
    EXPECT_EQ(rec.frames_[1].pixels.bytes(), expected);
    // The settle frame is cheap: not rendered, no memory (the app drops it on arrival).
    EXPECT_EQ(rec.frames_[0].width, 64u);
    EXPECT_TRUE(rec.frames_[0].pixels.empty());
}

TEST(SimCamera, AKeptFramesBufferIsReusedOnceTheFrameIsDone) {
    SimCamera cam(small_settings(PixelFormat::Mono8), [] { return 90.0; });
    Recorder rec;
    cam.start(rec.handlers());
    for (std::size_t i = 1; i <= 3; ++i) {
        cam.trigger(tag(i, 0, true));
        ASSERT_TRUE(rec.wait_frames(i));
        rec.release_last_pixels();  // the encoder is done with it
    }
    cam.stop();
    const PixelPool::Stats s = cam.buffer_stats();
    EXPECT_EQ(s.allocated, 1u) << "one frame's memory serves every frame";
    EXPECT_EQ(s.reused, 2u);
}

/// Starts `cam` and keeps its worker busy in the first frame's handler (release() frees it).
void start_busy(SimCamera& cam, Recorder& rec) {
    rec.hold_first_frame();
    cam.start(rec.handlers());
    cam.trigger(tag(1, 0, true));
    ASSERT_TRUE(rec.wait_held());
}

TEST(SimCamera, QueueIsBoundedAndTheExcessIsCounted) {
    SimCamera cam(small_settings(), [] { return 0.0; });
    Recorder rec;
    ASSERT_NO_FATAL_FAILURE(start_busy(cam, rec));  // the rest queue up
    for (int i = 1; i <= static_cast<int>(SimCamera::kMaxPending) + 3; ++i)
        cam.trigger(tag(1, i, false));
    EXPECT_EQ(cam.stats().triggers_dropped, 3u);
    rec.release();
    ASSERT_TRUE(rec.wait_frames(SimCamera::kMaxPending + 1));
    cam.stop();
    ASSERT_EQ(rec.frames_.size(), SimCamera::kMaxPending + 1);
    for (std::size_t i = 0; i < rec.frames_.size(); ++i)
        EXPECT_EQ(rec.frames_[i].tag.index, static_cast<int>(i));
}

TEST(SimCamera, StopJoinsCleanlyWithTriggersPending) {
    SimCamera cam(small_settings(), [] { return 0.0; });
    Recorder rec;
    ASSERT_NO_FATAL_FAILURE(start_busy(cam, rec));
    for (int i = 1; i <= 10; ++i)
        cam.trigger(tag(1, i, true));
    // Release the busy worker only once stop() has discarded the queue.
    std::thread releaser([&] {
        eventually([&] { return cam.stats().triggers_discarded > 0; });
        rec.release();
    });
    cam.stop();
    rec.stopped = true;
    releaser.join();
    EXPECT_EQ(cam.stats().triggers_discarded, 10u);
    EXPECT_EQ(rec.frames_.size(), 1u);
    EXPECT_FALSE(cam.online());
    cam.trigger(tag(2, 0, true));  // after stop: dropped, no handler runs
    EXPECT_EQ(cam.stats().triggers_dropped, 1u);
    EXPECT_EQ(rec.late_calls.load(), 0);
    EXPECT_EQ(rec.frames_.size(), 1u);
}

TEST(SimCamera, TriggerBeforeStartIsDroppedAndRestartWorks) {
    SimCamera cam(small_settings(), [] { return 0.0; });
    cam.trigger(tag(1, 0, true));
    EXPECT_EQ(cam.stats().triggers_dropped, 1u);
    Recorder rec;
    cam.start(rec.handlers());
    cam.stop();
    cam.start(rec.handlers());
    cam.trigger(tag(2, 0, true));
    ASSERT_TRUE(rec.wait_frames(1));
    EXPECT_EQ(rec.frames_[0].tag.cycle, 2u);
    EXPECT_THROW(cam.start(rec.handlers()), std::logic_error);
    cam.stop();
    EXPECT_EQ(rec.states_.size(), 4u);  // online, stopped, online, stopped
}

TEST(SimCamera, FailingHandlerIsCountedAndTheCameraKeepsGoing) {
    SimCamera cam(small_settings(), [] { return 0.0; });
    Recorder rec;
    auto handlers = rec.handlers();
    auto record = handlers.on_frame;
    handlers.on_frame = [record](Frame f) {
        if (f.tag.index == 0) throw std::runtime_error("disk full");
        record(std::move(f));
    };
    cam.start(handlers);
    cam.trigger(tag(1, 0, true));
    cam.trigger(tag(1, 1, true));
    ASSERT_TRUE(rec.wait_frames(1));
    cam.stop();
    EXPECT_EQ(rec.frames_[0].tag.index, 1);
    EXPECT_EQ(cam.stats().frames_failed, 1u);
}

TEST(SimCamera, BadSettingsAreRejectedWithTheReason) {
    auto message = [](SimCameraSettings s, std::function<double()> src) {
        try {
            SimCamera cam(std::move(s), std::move(src));
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    auto heading = [] { return 0.0; };
    auto s = small_settings();
    s.width = 0;
    EXPECT_NE(message(s, heading).find("size 0x48"), std::string::npos);
    s = small_settings();
    s.name.clear();
    EXPECT_NE(message(s, heading).find("name is empty"), std::string::npos);
    s = small_settings();
    s.scene = nullptr;
    EXPECT_NE(message(s, heading).find("no scene"), std::string::npos);
    EXPECT_NE(message(small_settings(), nullptr).find("heading source"), std::string::npos);
}

TEST(RenderedScene, AFieldOfViewOutsideTheCircleIsRejectedWithTheReason) {
    SceneParams p;
    p.fov_deg = 400;
    try {
        RenderedScene scene(p);
        ADD_FAILURE() << "fov_deg = 400 was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("fov_deg"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fg
