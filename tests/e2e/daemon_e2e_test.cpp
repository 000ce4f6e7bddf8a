// Black-box: the real `firegimbal --sim` against a real mosquitto on
// loopback. Checks the whole path: simulated controller on a pty -> serial
// code -> capture cycle -> simulated cameras -> JPEG XL -> atomic files ->
// CamEvents, and operator control back over MQTT.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kPrefix = "GGS/FWT/T01/";
const std::vector<std::string> kCameras = {"RGB", "ACR", "NIR"};

std::string test_config(const fs::path& storage, const std::string& uri) {
    std::ostringstream c;
    c << "[tower]\nname = T01\n"
      << "[capture]\ninterval_s = 0\nsettle_frames = 1\ntrigger_spacing_ms = 100\n"
      << "[storage]\nroot = " << storage.string() << "\n"
      << "[mqtt]\nuri = " << uri << "\nstatus_interval_s = 1\nreconnect_max_s = 1\n"
      << "[sim]\nslew_deg_s = 180\naccel_deg_s2 = 720\nsettle_ms = 100\n";
    for (const auto& cam : kCameras)
        c << "[camera." << cam << "]\nwidth = 320\nheight = 240\n";
    return c.str();
}

struct PnmSize {
    int width = 0;
    int height = 0;
};

// djxl decodes the file (the real decoder); returns the decoded size.
std::optional<PnmSize> decode_with_djxl(const fs::path& jxl, const fs::path& out_dir, bool color) {
    const fs::path out = out_dir / (jxl.stem().string() + (color ? ".ppm" : ".pgm"));
    auto djxl = Process::spawn({"/usr/bin/djxl", jxl.string(), out.string()}, out_dir / "djxl.log");
    if (djxl.wait_exit(30s) != 0) return std::nullopt;
    std::istringstream in(read_file(out));
    std::string magic;
    PnmSize s;
    in >> magic >> s.width >> s.height;
    return s;
}

class DaemonE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        probe_.connect(broker_.uri());
        probe_.subscribe(kPrefix + "#");
        write_file(config_path(), test_config(storage(), broker_.uri()));
    }

    fs::path storage() const { return dir_.path() / "images"; }
    fs::path config_path() const { return dir_.path() / "firegimbal.ini"; }
    fs::path log_path() const { return dir_.path() / "firegimbal.log"; }

    Process start_daemon(const std::vector<std::string>& extra = {}) {
        std::vector<std::string> argv = {bin_path("firegimbal"), "--sim",       "-c",
                                         config_path().string(), "--log-level", "debug"};
        argv.insert(argv.end(), extra.begin(), extra.end());
        return Process::spawn(argv, log_path());
    }

    // Waits for a CamEvent matching pred; returns it parsed.
    std::optional<nlohmann::json> wait_event(const std::function<bool(const nlohmann::json&)>& pred,
                                             std::chrono::milliseconds timeout) {
        auto m = probe_.wait_for(
            [&](const Received& r) {
                if (r.topic != kPrefix + "CamEvent") return false;
                auto j = nlohmann::json::parse(r.payload, nullptr, false);
                return !j.is_discarded() && pred(j);
            },
            timeout);
        if (!m) return std::nullopt;
        return nlohmann::json::parse(m->payload);
    }

    std::vector<nlohmann::json> events() const {
        std::vector<nlohmann::json> v;
        for (const auto& r : probe_.messages()) {
            if (r.topic == kPrefix + "CamEvent") v.push_back(nlohmann::json::parse(r.payload));
        }
        return v;
    }

    void expect_event_names_complete_file(const nlohmann::json& e) {
        const std::string camera = e.at("camera");
        const long long ts = e.at("timestamp");
        EXPECT_EQ(e.at("file"), camera + "/" + std::to_string(ts) + ".jxl");
        const fs::path file = storage() / e.at("file").get<std::string>();
        ASSERT_TRUE(fs::exists(file)) << file;
        EXPECT_EQ(fs::file_size(file), e.at("bytes").get<std::uint64_t>());
        const auto decoded = decode_with_djxl(file, dir_.path(), camera == "RGB");
        ASSERT_TRUE(decoded) << "djxl could not decode " << file;
        EXPECT_EQ(decoded->width, e.at("width").get<int>());
        EXPECT_EQ(decoded->height, e.at("height").get<int>());
        // Stored rotated 90 degrees counter-clockwise: the 320x240 sensor shows 240x320.
        EXPECT_EQ(decoded->width, 240);
        EXPECT_EQ(decoded->height, 320);
    }

    TempDir dir_{"fg-e2e"};
    Mosquitto broker_;
    MqttProbe probe_;
};

TEST_F(DaemonE2E, CapturesEveryCameraAndFollowsOperatorControl) {
    auto daemon = start_daemon();
    auto online = probe_.wait_for(MqttProbe::message_is(kPrefix + "Availability", "online"), 15s);
    ASSERT_TRUE(online) << read_file(log_path());

    // Every camera announces files that exist, are complete and decode.
    for (const auto& cam : kCameras) {
        auto e = wait_event([&](const nlohmann::json& j) { return j.at("camera") == cam; }, 30s);
        ASSERT_TRUE(e) << "no CamEvent for " << cam << "\n" << read_file(log_path());
        EXPECT_EQ(e->at("tower"), "T01");
        expect_event_names_complete_file(*e);
    }

    // Directed mode: the next cycles stop at 123.4 degrees.
    probe_.publish(kPrefix + "ControlCode", "1");
    probe_.publish(kPrefix + "TargetHDG", "123.4");
    std::map<std::string, std::uint64_t> first_pointed_cycle;
    for (const auto& cam : kCameras) {
        auto e = wait_event(
            [&](const nlohmann::json& j) {
                return j.at("camera") == cam && j.at("heading") == 1234;
            },
            30s);
        ASSERT_TRUE(e) << "no CamEvent at heading 1234 for " << cam << "\n"
                       << read_file(log_path());
        first_pointed_cycle[cam] = e->at("cycle");
        expect_event_names_complete_file(*e);
    }
    // Two more cycles: every later event still carries the directed heading.
    const std::uint64_t later = first_pointed_cycle["RGB"] + 2;
    ASSERT_TRUE(wait_event([&](const nlohmann::json& j) { return j.at("cycle") >= later; }, 30s));
    for (const auto& e : events()) {
        if (e.at("cycle") > first_pointed_cycle[e.at("camera")]) {
            EXPECT_EQ(e.at("heading"), 1234);
        }
    }

    // Status carries the mode, target and counters.
    auto status = probe_.wait_for(
        [](const Received& r) {
            if (r.topic != kPrefix + "Status") return false;
            const auto j = nlohmann::json::parse(r.payload, nullptr, false);
            return !j.is_discarded() && j.at("mode") == "point" &&
                   j.at("target_heading") == 123.4 && j.at("telemetry").at("hdg") == 123.4 &&
                   j.at("counters").at("frames_saved").get<int>() > 0;
        },
        10s);
    ASSERT_TRUE(status);
    const auto s = nlohmann::json::parse(status->payload);
    EXPECT_EQ(s.at("serial_open"), true);
    EXPECT_EQ(s.at("cameras_online"),
              nlohmann::json({{"ACR", true}, {"NIR", true}, {"RGB", true}}));
    EXPECT_GT(s.at("counters").at("frames_saved").get<int>(), 0);
    EXPECT_GT(s.at("counters").at("telemetry_lines").get<int>(), 0);

    // SIGTERM: exit 0 and the retained Availability says offline.
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0) << read_file(log_path());
    // Every file in the camera folders was announced, and nothing else is in them
    // (hidden folders such as the outbox's are the daemon's own).
    std::set<std::string> announced;
    for (const auto& e : events())
        announced.insert(e.at("file").get<std::string>());
    std::set<std::string> on_disk;
    for (const auto& cam : kCameras) {
        for (const auto& f : fs::directory_iterator(storage() / cam)) {
            on_disk.insert(fs::relative(f.path(), storage()).string());
        }
    }
    EXPECT_EQ(on_disk, announced);

    MqttProbe late;
    late.connect(broker_.uri());
    late.subscribe(kPrefix + "Availability");
    auto offline = late.wait_for(MqttProbe::on_topic(kPrefix + "Availability"), 5s);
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
    station.subscribe(kPrefix + "CamEvent", 1);
    station.disconnect();
    broker.stop();

    const fs::path storage = dir.path() / "images";
    write_file(dir.path() / "firegimbal.ini", test_config(storage, broker.uri()));
    auto daemon = Process::spawn(
        {bin_path("firegimbal"), "--sim", "-c", (dir.path() / "firegimbal.ini").string()},
        dir.path() / "firegimbal.log");
    ASSERT_TRUE(wait_until([&] { return saved_files(storage).size() >= 6; }, 60s))
        << read_file(dir.path() / "firegimbal.log");
    const std::vector<fs::path> saved_while_down = saved_files(storage);

    broker.start();
    station.connect(broker.uri());
    for (const auto& file : saved_while_down) {
        const std::string rel = fs::relative(file, storage).string();
        auto e = station.wait_for(
            [&](const Received& r) {
                return r.payload.find("\"" + rel + "\"") != std::string::npos;
            },
            30s);
        EXPECT_TRUE(e) << "no CamEvent for " << rel << "\n"
                       << read_file(dir.path() / "firegimbal.log");
    }
    std::map<std::string, long long> last_timestamp;
    for (const auto& r : station.messages()) {
        const auto j = nlohmann::json::parse(r.payload);
        const std::string cam = j.at("camera");
        EXPECT_GT(j.at("timestamp").get<long long>(), last_timestamp[cam])
            << "out of order: " << cam;
        last_timestamp[cam] = j.at("timestamp");
    }
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0);
}

TEST_F(DaemonE2E, GarbledCommandLineFlagExitsWithUsageError) {
    auto daemon = start_daemon({"--no-such-flag"});
    EXPECT_EQ(daemon.wait_exit(10s), 64);
    EXPECT_NE(read_file(log_path()).find("no-such-flag"), std::string::npos);
}

TEST_F(DaemonE2E, BadConfigValueExitsWithConfigErrorNamingKeyAndLine) {
    write_file(config_path(), "[capture]\nsettle_frames = -1\n");
    auto daemon = start_daemon({"--check-config"});
    EXPECT_EQ(daemon.wait_exit(10s), 78);
    const std::string log = read_file(log_path());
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
