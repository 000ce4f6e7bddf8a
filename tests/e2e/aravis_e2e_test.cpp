// Black-box: the real `firegimbal` with four real Aravis cameras
// (`arv-fake-gv-camera-0.8` at 2464x2056, backend = aravis, device_id =
// 127.0.0.N), the in-process simulated motor controller (--sim keeps aravis
// cameras real) and a real mosquitto, all inside a private network namespace
// this test creates. Proves: every kept frame of every camera is saved in its
// own folder and announced; killing one camera marks it offline in Status
// while the other three keep delivering, and it comes back after a restart
// without restarting the daemon; SIGTERM ends the daemon within 10 s while every
// camera is frozen or dead at the configured maxima of its timeouts.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>

#include "tests/support/fake_camera.hpp"
#include "tests/support/net_namespace.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
const std::vector<std::pair<std::string, std::string>> kCameras = {
    {"RGB", "127.0.0.2"}, {"ACR", "127.0.0.3"}, {"NIR", "127.0.0.4"}, {"SWIR", "127.0.0.5"}};

const auto* const kNetns = ::testing::AddGlobalTestEnvironment(
    new NetNamespaceEnvironment({"127.0.0.2", "127.0.0.3", "127.0.0.4", "127.0.0.5"}));

// Full-size Mono8 frames from every camera, two encoder workers, a cycle every 2 s.
void configure(TowerConfig& c) {
    c.set("capture", "interval_s", 2LL)
        .set("capture", "settle_frames", 2LL)
        .set("capture", "trigger_spacing_ms", 150LL)
        .set("jxl", "workers", 2LL)
        .remove("mqtt", "reconnect_max_s")
        .set("sim", "slew_deg_s", 360LL)
        .set("sim", "accel_deg_s2", 2000LL)
        .set("sim", "settle_ms", 50LL)
        .cameras({}, 0, 0);
    for (const auto& [name, address] : kCameras) {
        const std::string s = "camera." + name;
        c.set(s, "backend", "aravis").set(s, "device_id", address).set(s, "pixel_format", "Mono8");
        c.set(s, "width", 2464LL).set(s, "height", 2056LL).set(s, "packet_size", 8000LL);
        c.set(s, "reopen_max_s", 1LL);
    }
}

class AravisE2E : public TowerTest {
  protected:
    AravisE2E() : TowerTest(Options{.dir_prefix = "fg-aravis-e2e"}) {}

    void SetUp() override {
        for (const auto& [name, address] : kCameras) {
            fakes_.emplace_back(address, "FG-" + name, project_genicam(),
                                dir_.path() / ("fake-" + name + ".log"));
            fakes_.back().start();
        }
        TowerTest::SetUp();
        configure(tower_.config());
    }
    fs::path storage() const { return tower_.storage(); }

    // CamEvents received so far, per camera.
    std::map<std::string, std::vector<Json>> events() const {
        std::map<std::string, std::vector<Json>> by_camera;
        for (const auto& m : probe_.messages()) {
            if (m.topic != topic("CamEvent")) continue;
            Json e = Json::parse(m.payload);
            by_camera[e["camera"].get<std::string>()].push_back(e);
        }
        return by_camera;
    }
    std::optional<Json> wait_status(const JsonPred& pred, std::chrono::milliseconds timeout) {
        return fg::test::wait_status(probe_, pred, timeout);
    }

    std::vector<FakeCamera> fakes_;
};

TEST_F(AravisE2E, FourCamerasEveryKeptFrameSavedAndAnnouncedAndOneSurvivesAKill) {
    auto& daemon = tower_.start();
    auto each_has = [&](std::size_t n) {
        auto ev = events();
        for (const auto& [name, a] : kCameras)
            if (ev[name].size() < n) return false;
        return true;
    };
    ASSERT_TRUE(wait_until([&] { return each_has(2); }, 90s)) << tower_.log();

    // Every announced frame is complete on disk, in its camera's folder, rotated.
    for (const auto& [name, list] : events()) {
        for (const auto& e : list) {
            const fs::path f = storage() / e["file"].get<std::string>();
            ASSERT_TRUE(fs::exists(f)) << f;
            EXPECT_EQ(fs::file_size(f), e["bytes"].get<std::uint64_t>());
            EXPECT_EQ(e["file"].get<std::string>().rfind(name + "/", 0), 0u);
            EXPECT_EQ(e["width"], 2056);
            EXPECT_EQ(e["height"], 2464);
        }
    }
    // Every kept frame a camera delivered is announced: delivered == saved == events.
    probe_.clear();
    auto quiet = wait_status(
        [&](const Json& s) {
            std::uint64_t delivered = 0;
            for (const auto& [name, a] : kCameras)
                delivered += s["camera_counters"][name]["frames_delivered"].get<std::uint64_t>();
            return delivered > 0 && s["counters"]["frames_saved"] == delivered &&
                   s["counters"]["frames_dropped"] == 0 && s["counters"]["frames_failed"] == 0;
        },
        30s);
    ASSERT_TRUE(quiet) << "no Status with every delivered frame saved";
    for (const auto& [name, a] : kCameras) {
        EXPECT_EQ((*quiet)["camera_counters"][name]["frames_failed"], 0) << name;
        EXPECT_TRUE((*quiet)["cameras_online"][name].get<bool>()) << name;
    }

    // Kill SWIR: it goes offline, the others keep delivering, then it comes back.
    fakes_[3].kill();
    ASSERT_TRUE(
        wait_status([](const Json& s) { return !s["cameras_online"]["SWIR"].get<bool>(); }, 30s))
        << "killed camera not reported offline";
    probe_.clear();
    ASSERT_TRUE(wait_until(
        [&] {
            auto ev = events();
            return ev["RGB"].size() >= 1 && ev["ACR"].size() >= 1 && ev["NIR"].size() >= 1;
        },
        30s))
        << "the other cameras stopped while SWIR was down";
    fakes_[3].start();
    ASSERT_TRUE(
        wait_status([](const Json& s) { return s["cameras_online"]["SWIR"].get<bool>(); }, 40s))
        << "SWIR did not come back";
    probe_.clear();
    ASSERT_TRUE(wait_until([&] { return events()["SWIR"].size() >= 1; }, 30s))
        << "no SWIR frame after the restart";
    EXPECT_TRUE(daemon.running()) << "the daemon was not restarted";

    tower_.stop();
}

// Issue 9 item 13: stopping ignored the stop token between retries and stopped the
// cameras one after another, so at the configured maxima SIGTERM could take minutes.
TEST_F(AravisE2E, SigtermExitsWithinTenSecondsWhileEveryCameraIsFrozenOrDead) {
    for (const auto& [name, address] : kCameras) {
        const std::string s = "camera." + name;
        tower_.config().set(s, "frame_timeout_ms", 60000LL).set(s, "frame_retries", 10LL);
        tower_.config().set(s, "reopen_max_s", 600LL);
    }
    auto& daemon = tower_.start();
    auto all_online = [](const Json& s) {
        for (const auto& [name, a] : kCameras)
            if (!s["cameras_online"][name].get<bool>()) return false;
        return true;
    };
    ASSERT_TRUE(wait_status(all_online, 60s)) << tower_.log();
    probe_.clear();  // from now on only Status published after the freeze counts
    for (std::size_t i = 0; i + 1 < fakes_.size(); ++i)
        fakes_[i].signal(SIGSTOP);  // frozen: every control call and frame now times out
    fakes_.back().kill();
    // Wait until the daemon noticed (a camera offline): its threads are now retrying.
    ASSERT_TRUE(wait_status([&](const Json& s) { return !all_online(s); }, 30s)) << tower_.log();
    const auto sent = std::chrono::steady_clock::now();
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(10s), 0) << tower_.log();
    EXPECT_LT(std::chrono::steady_clock::now() - sent, 10s);
}

}  // namespace
}  // namespace fg::test
