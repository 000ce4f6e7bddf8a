// `camera NAME off|on` on the in-process simulator's control FIFO (docs/simulator.md).
#include "io/camera/sim_camera_power.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

const std::vector<std::string> kCameras{"RGB", "NIR"};

TEST(CameraPowerLine, OffAndOnNameTheCameraAndTheState) {
    const auto off = parse_camera_power_line("camera NIR off", kCameras);
    ASSERT_TRUE(off);
    const auto* line = std::get_if<CameraPowerLine>(&*off);
    ASSERT_NE(line, nullptr);
    EXPECT_EQ(line->camera, "NIR");
    EXPECT_FALSE(line->on);
    const auto on = parse_camera_power_line("  camera RGB on\r", kCameras);
    ASSERT_TRUE(on);
    ASSERT_TRUE(std::holds_alternative<CameraPowerLine>(*on));
    EXPECT_TRUE(std::get<CameraPowerLine>(*on).on);
}

TEST(CameraPowerLine, OtherLinesAreLeftToTheMotorSimulator) {
    EXPECT_FALSE(parse_camera_power_line("stall on", kCameras));
    EXPECT_FALSE(parse_camera_power_line("clear", kCameras));
    EXPECT_FALSE(parse_camera_power_line("cameras", kCameras));
}

TEST(CameraPowerLine, AMalformedLineOrAnUnknownCameraIsAnErrorNamingWhatIsAllowed) {
    for (const char* bad : {"camera", "camera NIR", "camera NIR of", "camera NIR off now"}) {
        const auto r = parse_camera_power_line(bad, kCameras);
        ASSERT_TRUE(r) << bad;
        const auto* error = std::get_if<std::string>(&*r);
        ASSERT_NE(error, nullptr) << bad;
        EXPECT_NE(error->find("camera NAME off|on"), std::string::npos) << *error;
        EXPECT_NE(error->find("RGB, NIR"), std::string::npos) << *error;
    }
    const auto r = parse_camera_power_line("camera ACR off", kCameras);
    ASSERT_TRUE(r);
    ASSERT_TRUE(std::holds_alternative<std::string>(*r));
    EXPECT_NE(std::get<std::string>(*r).find("no camera 'ACR'; allowed: RGB, NIR"),
              std::string::npos)
        << std::get<std::string>(*r);
}

TEST(SimCameraPowerSwitches, ACameraIsOnUntilSwitchedOffAndClearSwitchesEveryOneOn) {
    SimCameraPower p;
    EXPECT_TRUE(p.on("RGB"));
    p.set("RGB", false);
    p.set("NIR", false);
    EXPECT_FALSE(p.on("RGB"));
    p.set("RGB", true);
    EXPECT_TRUE(p.on("RGB"));
    EXPECT_FALSE(p.on("NIR"));
    p.all_on();
    EXPECT_TRUE(p.on("NIR"));
}

}  // namespace
}  // namespace fg
