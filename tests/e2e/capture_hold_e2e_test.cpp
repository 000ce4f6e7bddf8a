// Black-box (issue 9 item 9): with no camera online no capture cycle starts.
// The real `firegimbal --sim` (simulated motor controller) with one real Aravis
// camera (`arv-fake-gv-camera-0.8` at 127.0.0.2) that is not there at first,
// and a real mosquitto, inside a private network namespace this test creates.
// While the camera is missing, Status says capture_held "no camera online" and
// no cycle completes or aborts although telemetry flows; once the camera is
// started the cycles resume by themselves and capture_held is null again.

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/fake_camera.hpp"
#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/net_namespace.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kPrefix = "GGS/FWT/T01/";

const auto* const kNetns =
    ::testing::AddGlobalTestEnvironment(new NetNamespaceEnvironment({"127.0.0.2"}));

// Cycles back to back: without the hold, several would complete in a second.
std::string config(const fs::path& storage, const std::string& uri) {
    std::ostringstream c;
    c << "[tower]\nname = T01\n"
      << "[capture]\ninterval_s = 0\nsettle_frames = 0\ntrigger_spacing_ms = 50\n"
      << "[storage]\nroot = " << storage.string() << "\n"
      << "[mqtt]\nuri = " << uri << "\nstatus_interval_s = 1\n"
      << "[sim]\nslew_deg_s = 360\naccel_deg_s2 = 2000\nsettle_ms = 50\n"
      << "[camera.RGB]\nbackend = aravis\ndevice_id = 127.0.0.2\npixel_format = Mono8\n"
      << "width = 2464\nheight = 2056\npacket_size = 8000\nreopen_max_s = 1\n";
    return c.str();
}

class CaptureHoldE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        probe_.connect(broker_.uri());
        probe_.subscribe(kPrefix + "Status");
        write_file(dir_.path() / "fg.ini", config(dir_.path() / "images", broker_.uri()));
    }
    std::string log() const { return read_file(dir_.path() / "firegimbal.log"); }

    std::optional<Json> wait_status(const std::function<bool(const Json&)>& pred,
                                    std::chrono::milliseconds timeout) {
        auto m = probe_.wait_for([&](const Received& r) { return pred(Json::parse(r.payload)); },
                                 timeout);
        if (!m) return std::nullopt;
        return Json::parse(m->payload);
    }

    TempDir dir_{"fg-e2e-hold"};
    FakeCamera camera_{"127.0.0.2", "FG-RGB", project_genicam(), dir_.path() / "fake-RGB.log"};
    Mosquitto broker_;
    MqttProbe probe_;
};

TEST_F(CaptureHoldE2E, NoCycleStartsWithNoCameraOnlineAndCyclesResumeWhenOneComesOnline) {
    auto daemon = Process::spawn({bin_path("firegimbal"), "--sim", "-c",
                                  (dir_.path() / "fg.ini").string(), "--log-level", "debug"},
                                 dir_.path() / "firegimbal.log");
    // Several seconds of telemetry with the camera missing.
    auto held = wait_status(
        [](const Json& s) {
            return s.at("uptime_s").get<double>() >= 4.0 &&
                   s.at("counters").at("telemetry_lines").get<std::uint64_t>() > 10;
        },
        30s);
    ASSERT_TRUE(held) << log();
    EXPECT_EQ(held->at("capture_held"), "no camera online") << held->dump();
    EXPECT_EQ(held->at("cameras_online").at("RGB"), false) << held->dump();
    EXPECT_EQ(held->at("counters").at("cycles_completed"), 0) << held->dump();
    EXPECT_EQ(held->at("counters").at("cycles_aborted"), 0) << held->dump();
    EXPECT_EQ(held->at("mode"), "sweep") << held->dump();

    camera_.start();
    auto capturing = wait_status(
        [](const Json& s) {
            return s.at("cameras_online").at("RGB") == true &&
                   s.at("counters").at("cycles_completed").get<std::uint64_t>() > 0 &&
                   s.at("counters").at("frames_saved").get<std::uint64_t>() > 0;
        },
        60s);
    ASSERT_TRUE(capturing) << "no cycle after the camera came online\n" << log();
    EXPECT_TRUE(capturing->at("capture_held").is_null()) << capturing->dump();
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0);
}

}  // namespace
}  // namespace fg::test
