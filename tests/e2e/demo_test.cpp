// Black-box: `firegimbal --sim --demo` against a real mosquitto. Every
// announced file must be byte-identical to assets/test_smoke.jxl, and the
// CamEvent must describe that image (its displayed size), not the camera's
// frame. A missing or bogus demo image fails start-up with exit 78.

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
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
const std::vector<std::string> kCameras = {"RGB", "NIR"};
const fs::path kAsset = fs::path(FG_SOURCE_DIR) / "assets" / "test_smoke.jxl";
// scripts/make-test-smoke.sh renders it 1280x1024, stored upright.
constexpr int kAssetWidth = 1280;
constexpr int kAssetHeight = 1024;

std::string demo_config(const fs::path& storage, const std::string& uri) {
    std::ostringstream c;
    c << "[tower]\nname = T01\n"
      << "[capture]\ninterval_s = 0\nsettle_frames = 1\ntrigger_spacing_ms = 100\n"
      << "[storage]\nroot = " << storage.string() << "\n"
      << "[mqtt]\nuri = " << uri << "\nstatus_interval_s = 1\nreconnect_max_s = 1\n"
      << "[sim]\nslew_deg_s = 180\naccel_deg_s2 = 720\nsettle_ms = 100\n";
    // 320x240 sensor rotated ccw90: the encoder would have made 240x320 files.
    for (const auto& cam : kCameras)
        c << "[camera." << cam << "]\nwidth = 320\nheight = 240\n";
    return c.str();
}

// Sets an environment variable for the daemons this test starts; restores it after.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const std::string& value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnv() {
        if (old_) {
            ::setenv(name_, old_->c_str(), 1);
        } else {
            ::unsetenv(name_);
        }
    }

  private:
    const char* name_;
    std::optional<std::string> old_;
};

class DemoE2E : public ::testing::Test {
  protected:
    fs::path storage() const { return dir_.path() / "images"; }
    fs::path config_path() const { return dir_.path() / "firegimbal.ini"; }
    fs::path log_path() const { return dir_.path() / "firegimbal.log"; }

    Process start_daemon(const std::vector<std::string>& extra) {
        std::vector<std::string> argv = {bin_path("firegimbal"), "--sim", "-c",
                                         config_path().string()};
        argv.insert(argv.end(), extra.begin(), extra.end());
        return Process::spawn(argv, log_path());
    }

    TempDir dir_{"fg-demo"};
};

TEST_F(DemoE2E, EveryAnnouncedFileIsTheBundledImage) {
    Mosquitto broker;
    broker.start();
    MqttProbe probe;
    probe.connect(broker.uri());
    probe.subscribe(kPrefix + "CamEvent");
    write_file(config_path(), demo_config(storage(), broker.uri()));
    const std::string asset = read_file(kAsset);
    ASSERT_GT(asset.size(), 1000u);

    auto daemon = start_daemon({"--demo", "--log-level", "debug"});
    std::set<std::string> seen;
    for (int i = 0; i < 4; ++i) {  // two cycles' worth: every camera at least once
        auto m = probe.wait_for(
            [&](const Received& r) {
                const auto j = nlohmann::json::parse(r.payload, nullptr, false);
                return !j.is_discarded() && !seen.contains(j.at("file").get<std::string>());
            },
            30s);
        ASSERT_TRUE(m) << "no new CamEvent\n" << read_file(log_path());
        const auto e = nlohmann::json::parse(m->payload);
        const std::string file = e.at("file");
        seen.insert(file);
        EXPECT_EQ(e.at("tower"), "T01");
        EXPECT_EQ(file, e.at("camera").get<std::string>() + "/" +
                            std::to_string(e.at("timestamp").get<long long>()) + ".jxl");
        EXPECT_EQ(read_file(storage() / file), asset) << file << " differs from " << kAsset;
        EXPECT_EQ(e.at("bytes").get<std::size_t>(), asset.size());
        EXPECT_EQ(e.at("width"), kAssetWidth) << "width is the demo image's, not the frame's";
        EXPECT_EQ(e.at("height"), kAssetHeight);
    }
    std::set<std::string> cameras;
    for (const auto& f : seen)
        cameras.insert(f.substr(0, f.find('/')));
    EXPECT_EQ(cameras, std::set<std::string>(kCameras.begin(), kCameras.end()));
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0) << read_file(log_path());
}

TEST_F(DemoE2E, FindsTheAssetInTheSourceTreeByDefault) {
    write_file(config_path(), demo_config(storage(), "tcp://127.0.0.1:1"));
    auto check = start_daemon({"--demo", "--check-config"});
    EXPECT_EQ(check.wait_exit(10s), 0) << read_file(log_path());
}

TEST_F(DemoE2E, MissingDemoImageFailsStartUpNamingWhereItLooked) {
    write_file(config_path(), demo_config(storage(), "tcp://127.0.0.1:1"));
    const fs::path missing = dir_.path() / "no-such.jxl";
    ScopedEnv env("FIREGIMBAL_DEMO_FILE", missing.string());
    auto daemon = start_daemon({"--demo"});
    EXPECT_EQ(daemon.wait_exit(10s), 78);
    const std::string log = read_file(log_path());
    EXPECT_NE(log.find("test_smoke.jxl was not found"), std::string::npos) << log;
    EXPECT_NE(log.find(missing.string()), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(storage() / "RGB")) << "nothing is captured without the image";
}

TEST_F(DemoE2E, ADemoFileThatIsNotJpegXlIsRefused) {
    write_file(config_path(), demo_config(storage(), "tcp://127.0.0.1:1"));
    const fs::path bogus = dir_.path() / "bogus.jxl";
    write_file(bogus, "P5\n1 1\n255\n\x7f");
    ScopedEnv env("FIREGIMBAL_DEMO_FILE", bogus.string());
    auto daemon = start_daemon({"--demo", "--check-config"});
    EXPECT_EQ(daemon.wait_exit(10s), 78);
    const std::string log = read_file(log_path());
    EXPECT_NE(log.find("is not a usable JPEG XL image"), std::string::npos) << log;
}

}  // namespace
}  // namespace fg::test
