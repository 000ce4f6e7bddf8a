// A sim camera switched off by its power switch (`camera NAME off`) goes offline, takes no
// trigger, and comes back online and delivers frames when switched on again.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "app/rendered_scene.hpp"
#include "io/camera/sim_camera.hpp"
#include "tests/support/frames.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;

struct State {
    bool online;
    std::string reason;
};

class Watch {
  public:
    Camera::Handlers handlers() {
        return {[this](Frame) {
                    std::lock_guard lock(m_);
                    ++frames_;
                    cv_.notify_all();
                },
                [this](bool online, const std::string& reason) {
                    std::lock_guard lock(m_);
                    states_.push_back({online, reason});
                    cv_.notify_all();
                },
                {},
                {}};
    }
    bool wait_states(std::size_t n) {
        std::unique_lock lock(m_);
        return cv_.wait_for(lock, 10s, [&] { return states_.size() >= n; });
    }
    bool wait_frames(std::size_t n) {
        std::unique_lock lock(m_);
        return cv_.wait_for(lock, 10s, [&] { return frames_ >= n; });
    }
    std::vector<State> states() {
        std::lock_guard lock(m_);
        return states_;
    }

  private:
    std::mutex m_;
    std::condition_variable cv_;
    std::vector<State> states_;
    std::size_t frames_ = 0;
};

TriggerTag kept(std::uint64_t cycle) {
    return test::trigger_tag(cycle, 0, true, 10.0, 1765572000000 + static_cast<long>(cycle));
}

TEST(SimCameraSwitch, SwitchedOffItGoesOfflineTakesNoTriggerAndSwitchedOnItDeliversAgain) {
    auto power = std::make_shared<SimCameraPower>();
    SimCameraSettings s;
    s.name = "NIR";
    s.width = 32;
    s.height = 24;
    s.scene = std::make_shared<RenderedScene>(SceneParams{});
    s.power = power;
    SimCamera cam(s, [] { return 0.0; });
    Watch w;
    cam.start(w.handlers());
    ASSERT_TRUE(w.wait_states(1));
    ASSERT_TRUE(cam.trigger(kept(1)));
    ASSERT_TRUE(w.wait_frames(1));

    power->set("NIR", false);
    ASSERT_TRUE(w.wait_states(2));
    EXPECT_FALSE(w.states()[1].online);
    EXPECT_NE(w.states()[1].reason.find("switched off"), std::string::npos);
    EXPECT_FALSE(cam.online());
    EXPECT_FALSE(cam.trigger(kept(2)));

    power->set("NIR", true);
    ASSERT_TRUE(w.wait_states(3));
    EXPECT_TRUE(w.states()[2].online);
    EXPECT_TRUE(cam.online());
    ASSERT_TRUE(cam.trigger(kept(3)));
    EXPECT_TRUE(w.wait_frames(2));
    cam.stop();
    EXPECT_EQ(cam.stats().triggers_dropped, 1u);
}

}  // namespace
}  // namespace fg
