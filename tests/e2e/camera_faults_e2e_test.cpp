// Black-box: a real GigE camera (`arv-fake-gv-camera-0.8`, full-size frames)
// SIGKILLed in the middle of streaming a frame (issue 11, fault injection),
// next to a simulated camera, with the real `firegimbal --sim` and a real
// mosquitto, all inside a private network namespace this test creates.
//
// "Mid-frame" is observed, not hoped for: the namespace's UDP counter
// (/proc/net/snmp, OutDatagrams) is polled every millisecond, and the camera
// is killed while a burst of stream packets is under way (a frame is some 600
// packets). Then: the camera is offline with a reason in Status, the other
// camera keeps capturing, no partial file is left, and the camera comes back
// when restarted, without restarting the daemon.

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "tests/support/fake_camera.hpp"
#include "tests/support/net_namespace.hpp"
#include "tests/support/saved_images.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

const auto* const kNetns =
    ::testing::AddGlobalTestEnvironment(new NetNamespaceEnvironment({"127.0.0.2"}));

/// UDP datagrams sent in this network namespace so far (/proc/net/snmp "Udp:" OutDatagrams).
long long udp_datagrams_sent() {
    std::ifstream in("/proc/net/snmp");
    std::string line, header;
    while (std::getline(in, line)) {
        if (!line.starts_with("Udp:")) continue;
        if (header.empty()) {
            header = line;
            continue;
        }
        std::istringstream names(header), values(line);
        std::string name, value;
        while (names >> name && values >> value)
            if (name == "OutDatagrams") return std::stoll(value);
    }
    return -1;
}

class CameraFaults : public TowerTest {
  protected:
    CameraFaults() : TowerTest(Options{.dir_prefix = "fg-e2e-camf"}) {}
    void SetUp() override {
        nir_.start();
        TowerTest::SetUp();
        station_.connect(broker_.uri());
        station_.subscribe(topic("CamEvent"));
        auto& c = tower_.config();
        c.set("capture", "interval_s", 1LL).set("jxl", "workers", 2LL);
        c.cameras({"RGB"}, 160, 120);  // simulated
        const std::string s = "camera.NIR";
        c.set(s, "backend", "aravis").set(s, "device_id", nir_.address());
        c.set(s, "pixel_format", "Mono8").set(s, "width", 2464LL).set(s, "height", 2056LL);
        c.set(s, "packet_size", 8000LL).set(s, "reopen_max_s", 1LL);
    }
    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }
    std::size_t announced(const std::string& camera) const {
        std::size_t n = 0;
        for (const auto& e : events(station_))
            n += e.at("camera") == camera;
        return n;
    }

    FakeCamera nir_{"127.0.0.2", "FG-NIR", project_genicam(), dir_.path() / "fake-NIR.log"};
    MqttProbe station_;  // never cleared: every CamEvent
};

TEST_F(CameraFaults, ACameraKilledMidFrameGoesOfflineWithAReasonTheOtherGoesOnAndItComesBack) {
    tower_.start();
    ASSERT_TRUE(wait_until([&] { return announced("NIR") >= 2; }, 60s)) << tower_.log();

    // Wait for a frame on the wire, then kill the camera inside it.
    long long last = udp_datagrams_sent();
    ASSERT_GE(last, 0) << "no Udp line in /proc/net/snmp";
    long long burst = 0;
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(1ms);
        const long long now = udp_datagrams_sent();
        burst = now - last;
        last = now;
        if (burst >= 20) break;  // stream packets: GVCP sends a few per second
    }
    ASSERT_GE(burst, 20) << "no frame seen on the wire";
    nir_.kill();
    std::cout << "killed the camera " << burst << " datagrams into a burst\n";

    const auto offline = wait_status(
        probe_, [](const Json& s) { return s["cameras_online"]["NIR"] == false; }, 30s);
    ASSERT_TRUE(offline) << "the killed camera is not reported offline\n" << tower_.log();
    const std::string reason = (*offline)["camera_counters"]["NIR"].value("state_reason", "");
    EXPECT_FALSE(reason.empty()) << "offline without a reason: " << *offline;
    const std::size_t rgb = announced("RGB");
    EXPECT_TRUE(wait_until([&] { return announced("RGB") >= rgb + 2; }, 30s))
        << "the other camera stopped with the killed one\n"
        << tower_.log();
    EXPECT_EQ(stray_files(tower_.storage()), Strings{}) << "a partial file of the killed frame";

    nir_.start();
    EXPECT_TRUE(wait_status(
        probe_, [](const Json& s) { return s["cameras_online"]["NIR"] == true; }, 40s))
        << "the camera did not come back\n"
        << tower_.log();
    const std::size_t nir = announced("NIR");
    EXPECT_TRUE(wait_until([&] { return announced("NIR") > nir; }, 40s))
        << "no frame from the camera after its restart\n"
        << tower_.log();
    EXPECT_TRUE(tower_.process().running());
    tower_.stop();

    const Strings files = saved_images(tower_.storage());
    EXPECT_EQ(unannounced(files, events(station_)), Strings{});
    EXPECT_EQ(undecodable(tower_.storage(), files, dir_.path()), Strings{});
    EXPECT_EQ(stray_files(tower_.storage()), Strings{});
}

}  // namespace
}  // namespace fg::test
