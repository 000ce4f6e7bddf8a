// Black-box: `firegimbal --sim --demo` against a real mosquitto. Every
// announced file must be byte-identical to assets/test_smoke.jxl, and the
// CamEvent must describe that image (its displayed size), not the camera's
// frame. A missing or bogus demo image fails start-up with exit 78.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "tests/support/scoped_env.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::vector<std::string> kCameras = {"RGB", "NIR"};
const fs::path kAsset = fs::path(FG_SOURCE_DIR) / "assets" / "test_smoke.jxl";
// scripts/make-test-smoke.sh renders it 1280x1024, stored upright.
constexpr int kAssetWidth = 1280;
constexpr int kAssetHeight = 1024;

class DemoE2E : public ::testing::Test {
  protected:
    // 320x240 sensor rotated ccw90: the encoder would have made 240x320 files.
    void write_config(const std::string& uri) {
        tower_.config() = TowerConfig::simulated(tower_.storage(), uri)
                              .set("capture", "settle_frames", 1LL)
                              .set("capture", "trigger_spacing_ms", 100LL)
                              .cameras(kCameras, 320, 240);
    }
    Process& start_daemon(std::vector<std::string> args) {
        return tower_.start(TowerUnderTest::Launch().quiet().with(std::move(args)));
    }
    fs::path storage() const { return tower_.storage(); }
    std::string log() const { return tower_.log(); }

    TempDir dir_{"fg-demo"};
    TowerUnderTest tower_{dir_.path()};
};

TEST_F(DemoE2E, EveryAnnouncedFileIsTheBundledImage) {
    Mosquitto broker;
    broker.start();
    MqttProbe probe;
    probe.connect(broker.uri());
    probe.subscribe(topic("CamEvent"));
    write_config(broker.uri());
    const std::string asset = read_file(kAsset);
    ASSERT_GT(asset.size(), 1000u);

    auto& daemon = start_daemon({"--demo", "--log-level", "debug"});
    std::set<std::string> seen;
    for (int i = 0; i < 4; ++i) {  // two cycles' worth: every camera at least once
        auto m = probe.wait_for(
            [&](const Received& r) {
                const auto j = Json::parse(r.payload, nullptr, false);
                return !j.is_discarded() && !seen.contains(j.at("file").get<std::string>());
            },
            30s);
        ASSERT_TRUE(m) << "no new CamEvent\n" << log();
        const auto e = Json::parse(m->payload);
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
    EXPECT_EQ(daemon.wait_exit(20s), 0) << log();
}

TEST_F(DemoE2E, FindsTheAssetInTheSourceTreeByDefault) {
    write_config("tcp://127.0.0.1:1");
    auto& check = start_daemon({"--demo", "--check-config"});
    EXPECT_EQ(check.wait_exit(10s), 0) << log();
}

TEST_F(DemoE2E, MissingDemoImageFailsStartUpNamingWhereItLooked) {
    write_config("tcp://127.0.0.1:1");
    const fs::path missing = dir_.path() / "no-such.jxl";
    ScopedEnv env("FIREGIMBAL_DEMO_FILE", missing.string());
    auto& daemon = start_daemon({"--demo"});
    EXPECT_EQ(daemon.wait_exit(10s), 78);
    const std::string text = log();
    EXPECT_NE(text.find("test_smoke.jxl was not found"), std::string::npos) << text;
    EXPECT_NE(text.find(missing.string()), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(storage() / "RGB")) << "nothing is captured without the image";
}

TEST_F(DemoE2E, ADemoFileThatIsNotJpegXlIsRefused) {
    write_config("tcp://127.0.0.1:1");
    const fs::path bogus = dir_.path() / "bogus.jxl";
    write_file(bogus, "P5\n1 1\n255\n\x7f");
    ScopedEnv env("FIREGIMBAL_DEMO_FILE", bogus.string());
    auto& daemon = start_daemon({"--demo", "--check-config"});
    EXPECT_EQ(daemon.wait_exit(10s), 78);
    const std::string text = log();
    EXPECT_NE(text.find("is not a usable JPEG XL image"), std::string::npos) << text;
}

}  // namespace
}  // namespace fg::test
