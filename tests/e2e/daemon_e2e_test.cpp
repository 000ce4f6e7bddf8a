// Black-box: the real `firegimbal --sim` against a real mosquitto on
// loopback. Checks the whole path: simulated controller on a pty -> serial
// code -> capture cycle -> simulated cameras -> JPEG XL -> atomic files ->
// CamEvents, and operator control back over MQTT.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "tests/support/djxl.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::vector<std::string> kCameras = {"RGB", "ACR", "NIR"};

// One settle frame per cycle, three cameras at 320x240.
void three_cameras(TowerConfig& c) {
    c.set("capture", "settle_frames", 1LL).set("capture", "trigger_spacing_ms", 100LL);
    c.cameras(kCameras, 320, 240);
}

class DaemonE2E : public TowerTest {
  protected:
    void SetUp() override {
        TowerTest::SetUp();
        three_cameras(tower_.config());
    }

    void expect_event_names_complete_file(const Json& e) {
        const std::string camera = e.at("camera");
        const long long ts = e.at("timestamp");
        EXPECT_EQ(e.at("file"), camera + "/" + std::to_string(ts) + ".jxl");
        const fs::path file = tower_.storage() / e.at("file").get<std::string>();
        ASSERT_TRUE(fs::exists(file)) << file;
        EXPECT_EQ(fs::file_size(file), e.at("bytes").get<std::uint64_t>());
        const Pnm decoded = djxl_decode(file, dir_.path(), camera == "RGB" ? 3 : 1);
        EXPECT_EQ(decoded.width, e.at("width").get<std::uint32_t>());
        EXPECT_EQ(decoded.height, e.at("height").get<std::uint32_t>());
        // Stored rotated 90 degrees counter-clockwise: the 320x240 sensor shows 240x320.
        EXPECT_EQ(decoded.width, 240u);
        EXPECT_EQ(decoded.height, 320u);
    }
};

TEST_F(DaemonE2E, CapturesEveryCameraAndFollowsOperatorControl) {
    auto& daemon = tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();

    // Every camera announces files that exist, are complete and decode.
    for (const auto& cam : kCameras) {
        auto e = wait_event(probe_, [&](const Json& j) { return j.at("camera") == cam; });
        ASSERT_TRUE(e) << "no CamEvent for " << cam << "\n" << tower_.log();
        EXPECT_EQ(e->at("tower"), "T01");
        expect_event_names_complete_file(*e);
    }

    // Directed mode: the next cycles stop at 123.4 degrees.
    probe_.publish(topic("ControlCode"), "1");
    probe_.publish(topic("TargetHDG"), "123.4");
    std::map<std::string, std::uint64_t> first_pointed_cycle;
    for (const auto& cam : kCameras) {
        auto e = wait_event(probe_, [&](const Json& j) {
            return j.at("camera") == cam && j.at("heading") == 1234;
        });
        ASSERT_TRUE(e) << "no CamEvent at heading 1234 for " << cam << "\n" << tower_.log();
        first_pointed_cycle[cam] = e->at("cycle");
        expect_event_names_complete_file(*e);
    }
    // Two more cycles: every later event still carries the directed heading.
    const std::uint64_t later = first_pointed_cycle["RGB"] + 2;
    ASSERT_TRUE(wait_event(probe_, [&](const Json& j) { return j.at("cycle") >= later; }));
    for (const auto& e : events(probe_)) {
        if (e.at("cycle") > first_pointed_cycle[e.at("camera")]) {
            EXPECT_EQ(e.at("heading"), 1234);
        }
    }

    // Status carries the mode, target and counters.
    auto s = wait_status(probe_, [](const Json& j) {
        return j.at("mode") == "point" && j.at("target_heading") == 123.4 &&
               j.at("telemetry").at("hdg") == 123.4 &&
               j.at("counters").at("frames_saved").get<int>() > 0;
    });
    ASSERT_TRUE(s);
    EXPECT_EQ(s->at("serial_open"), true);
    EXPECT_EQ(s->at("cameras_online"), Json({{"ACR", true}, {"NIR", true}, {"RGB", true}}));
    EXPECT_GT(s->at("counters").at("frames_saved").get<int>(), 0);
    EXPECT_GT(s->at("counters").at("telemetry_lines").get<int>(), 0);

    // SIGTERM: exit 0 and the retained Availability says offline.
    tower_.stop();
    EXPECT_FALSE(daemon.running());
    // Every file in the camera folders was announced, and nothing else is in them
    // (hidden folders such as the outbox's are the daemon's own).
    std::set<std::string> announced;
    for (const auto& e : events(probe_))
        announced.insert(e.at("file").get<std::string>());
    std::set<std::string> on_disk;
    for (const auto& cam : kCameras) {
        for (const auto& f : fs::directory_iterator(tower_.storage() / cam)) {
            on_disk.insert(fs::relative(f.path(), tower_.storage()).string());
        }
    }
    EXPECT_EQ(on_disk, announced);

    MqttProbe late;
    late.connect(broker_.uri());
    late.subscribe(topic("Availability"));
    auto offline = late.wait_for(MqttProbe::on_topic(topic("Availability")), 5s);
    ASSERT_TRUE(offline);
    EXPECT_EQ(offline->payload, "offline");
    EXPECT_TRUE(offline->retained);
}

std::vector<fs::path> saved_files(const fs::path& root) {
    std::vector<fs::path> v;
    if (!fs::exists(root)) return v;
    for (const auto& f : fs::recursive_directory_iterator(root)) {
        if (f.is_regular_file() && f.path().extension() == ".jxl") v.push_back(f.path());
    }
    return v;
}

// The broker is down while the tower works: images are still saved, and once
// the broker is back every one of them is announced, in order per camera.
TEST(DaemonBrokerOutage, KeepsCapturingAndAnnouncesEveryFileAfterTheBrokerReturns) {
    TempDir dir("fg-e2e-outage");
    Mosquitto broker(Mosquitto::Options{.persistence = true, .extra_config = {}});
    broker.start();
    // A ground station with a persistent session: the broker keeps its
    // CamEvents while it is away, so none can slip past the test.
    MqttProbe station("fg-e2e-station");
    station.set_clean_session(false);
    station.connect(broker.uri());
    station.subscribe(topic("CamEvent"), 1);
    station.disconnect();
    broker.stop();

    TowerUnderTest tower(dir.path());
    tower.config() = TowerConfig::simulated(tower.storage(), broker.uri());
    three_cameras(tower.config());
    tower.start(TowerUnderTest::Launch().quiet());
    ASSERT_TRUE(wait_until([&] { return saved_files(tower.storage()).size() >= 6; }, 60s))
        << tower.log();
    const std::vector<fs::path> saved_while_down = saved_files(tower.storage());

    broker.start();
    station.connect(broker.uri());
    for (const auto& file : saved_while_down) {
        const std::string rel = fs::relative(file, tower.storage()).string();
        auto e = station.wait_for(
            [&](const Received& r) {
                return r.payload.find("\"" + rel + "\"") != std::string::npos;
            },
            30s);
        EXPECT_TRUE(e) << "no CamEvent for " << rel << "\n" << tower.log();
    }
    std::map<std::string, long long> last_timestamp;
    for (const auto& r : station.messages()) {
        const auto j = Json::parse(r.payload);
        const std::string cam = j.at("camera");
        EXPECT_GT(j.at("timestamp").get<long long>(), last_timestamp[cam])
            << "out of order: " << cam;
        last_timestamp[cam] = j.at("timestamp");
    }
    tower.stop();
}

TEST_F(DaemonE2E, GarbledCommandLineFlagExitsWithUsageError) {
    auto& daemon = tower_.start(TowerUnderTest::Launch().with({"--no-such-flag"}));
    EXPECT_EQ(daemon.wait_exit(10s), 64);
    EXPECT_NE(tower_.log().find("no-such-flag"), std::string::npos);
}

TEST_F(DaemonE2E, BadConfigValueExitsWithConfigErrorNamingKeyAndLine) {
    tower_.config() = TowerConfig().set("capture", "settle_frames", -1LL);
    auto& daemon = tower_.start(TowerUnderTest::Launch().with({"--check-config"}));
    EXPECT_EQ(daemon.wait_exit(10s), 78);
    const std::string log = tower_.log();
    EXPECT_NE(log.find(":2:"), std::string::npos) << log;
    EXPECT_NE(log.find("settle_frames"), std::string::npos) << log;
}

TEST(DaemonCli, ExampleConfigPassesCheckConfig) {
    TempDir dir;
    auto p = Process::spawn({bin_path("firegimbal"), "--check-config", "-c",
                             std::string(FG_SOURCE_DIR) + "/config/firegimbal.ini"},
                            dir.path() / "log");
    EXPECT_EQ(p.wait_exit(10s), 0) << read_file(dir.path() / "log");
}

}  // namespace
}  // namespace fg::test
