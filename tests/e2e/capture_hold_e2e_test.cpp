// Black-box (issue 9 item 9): with no camera online no capture cycle starts.
// The real `firegimbal --sim` (simulated motor controller) with one real Aravis
// camera (`arv-fake-gv-camera-0.8` at 127.0.0.2) that is not there at first,
// and a real mosquitto, inside a private network namespace this test creates.
// While the camera is missing, Status says capture_held "no camera online" and
// no cycle completes or aborts although telemetry flows; once the camera is
// started the cycles resume by themselves and capture_held is null again.

#include <gtest/gtest.h>

#include "tests/support/fake_camera.hpp"
#include "tests/support/net_namespace.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

const auto* const kNetns =
    ::testing::AddGlobalTestEnvironment(new NetNamespaceEnvironment({"127.0.0.2"}));

class CaptureHoldE2E : public TowerTest {
  protected:
    // Cycles back to back (the simulated tower's default): without the hold,
    // several would complete in a second. One Aravis camera, not there yet.
    void SetUp() override {
        TowerTest::SetUp();
        tower_.config().cameras({}, 0, 0);
        const std::string cam = "camera.RGB";
        tower_.config().set(cam, "backend", "aravis").set(cam, "device_id", "127.0.0.2");
        tower_.config().set(cam, "pixel_format", "Mono8").set(cam, "width", 2464LL);
        tower_.config().set(cam, "height", 2056LL).set(cam, "packet_size", 8000LL);
        tower_.config().set(cam, "reopen_max_s", 1LL);
    }

    FakeCamera camera_{"127.0.0.2", "FG-RGB", project_genicam(), dir_.path() / "fake-RGB.log"};
};

TEST_F(CaptureHoldE2E, NoCycleStartsWithNoCameraOnlineAndCyclesResumeWhenOneComesOnline) {
    tower_.start();
    // Several seconds of telemetry with the camera missing.
    auto held = wait_status(
        probe_,
        [](const Json& s) {
            return s.at("uptime_s").get<double>() >= 4.0 &&
                   s.at("counters").at("telemetry_lines").get<std::uint64_t>() > 10;
        },
        30s);
    ASSERT_TRUE(held) << tower_.log();
    EXPECT_EQ(held->at("capture_held"), "no camera online") << held->dump();
    EXPECT_EQ(held->at("cameras_online").at("RGB"), false) << held->dump();
    EXPECT_EQ(held->at("counters").at("cycles_completed"), 0) << held->dump();
    EXPECT_EQ(held->at("counters").at("cycles_aborted"), 0) << held->dump();
    EXPECT_EQ(held->at("mode"), "sweep") << held->dump();

    camera_.start();
    auto capturing = wait_status(
        probe_,
        [](const Json& s) {
            return s.at("cameras_online").at("RGB") == true &&
                   s.at("counters").at("cycles_completed").get<std::uint64_t>() > 0 &&
                   s.at("counters").at("frames_saved").get<std::uint64_t>() > 0;
        },
        60s);
    ASSERT_TRUE(capturing) << "no cycle after the camera came online\n" << tower_.log();
    EXPECT_TRUE(capturing->at("capture_held").is_null()) << capturing->dump();
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
