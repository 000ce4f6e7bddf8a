// Black-box: the panorama (issue 14 part 2, docs/delivery.md "Panorama") on the real
// `firegimbal --sim` with a 12-stop headings plan, against a real mosquitto. After the
// first lap each camera has <root>/panorama/<camera>/<ms>.jxl and a retained message on
// Panorama/<camera>; the strip is 12 tiles wide, and a stop's tile is that stop's saved
// frame (decoded by djxl, shrunk with OpenCV's INTER_AREA) at its heading. The real
// `firegimbalctl panorama` writes it as PNG, and says so clearly when none is retained.

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/panorama_message.hpp"
#include "tests/support/djxl.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kStops = 12;
constexpr int kTileHeight = 64;
constexpr int kSensorW = 160;  // RGB turned 90 degrees: shown 120 x 160
constexpr int kSensorH = 120;
constexpr int kTileWidth = 48;  // 120 x 64 / 160

bool is_panorama(const Received& r, const std::string& camera) {
    return r.topic == topic("Panorama/" + camera);
}

cv::Mat as_mat(const Pnm& p) {
    return cv::Mat(int(p.height), int(p.width), p.channels == 1 ? CV_8UC1 : CV_8UC3,
                   const_cast<std::uint8_t*>(p.pixels.data()))
        .clone();
}

// Mean absolute difference per sample.
double mad(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat d;
    cv::absdiff(a, b, d);
    const cv::Scalar s = cv::mean(d);
    return (s[0] + s[1] + s[2]) / a.channels();
}

struct CtlRun {
    std::optional<int> exit_code;
    std::string output;
};

class PanoramaE2E : public TowerTest {
  protected:
    PanoramaE2E() : TowerTest(Options{.dir_prefix = "fg-e2e-panorama"}) {}

    void configure() {
        tower_.config().cameras({"RGB", "NIR"}, kSensorW, kSensorH);
        tower_.config().set("camera.NIR", "rotate", "none");
        tower_.config()
            .set("sweep", "plan", "headings")
            .set("sweep", "start_deg", 0LL)
            .set("sweep", "step_deg", 30LL)
            .set("sweep", "count", static_cast<long long>(kStops))
            .set("sweep", "dwell_s", 0LL)
            .set("sim", "slew_deg_s", 720LL)
            .set("sim", "accel_deg_s2", 2880LL)
            .set("sim", "settle_ms", 50LL)
            .set("delivery", "panorama_height", static_cast<long long>(kTileHeight));
    }

    CtlRun ctl(const std::vector<std::string>& args) {
        const fs::path out = dir_.path() / ("ctl-" + std::to_string(++runs_) + ".log");
        std::vector<std::string> argv = {bin_path("firegimbalctl"), "--broker", broker_.uri(),
                                         "--tower", "T01"};
        argv.insert(argv.end(), args.begin(), args.end());
        auto p = Process::spawn(argv, out);
        CtlRun r;
        r.exit_code = p.wait_exit(20s);
        r.output = fs::exists(out) ? read_file(out) : "";
        return r;
    }

    int runs_ = 0;
};

TEST_F(PanoramaE2E, AfterOneLapOfTwelveStopsEachCameraHasAStripWithEachTileAtItsHeading) {
    configure();
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const auto msg = probe_.wait_for([](const Received& r) { return is_panorama(r, "RGB"); }, 25s);
    ASSERT_TRUE(msg) << "no panorama of RGB\n" << tower_.log();
    std::string error;
    const auto parsed = parse_panorama_payload(msg->payload, error);
    ASSERT_TRUE(parsed) << error;
    const PanoramaHeader& h = parsed->header;
    EXPECT_EQ(h.camera, "RGB");
    EXPECT_EQ(h.stops.size(), std::size_t{kStops});
    EXPECT_EQ(h.width, std::uint32_t{kStops * kTileWidth});  // the plan's 12 tiles
    EXPECT_EQ(h.height, std::uint32_t{kTileHeight});
    EXPECT_EQ(h.lap, 1u);

    // The saved strip is the published one.
    const fs::path file =
        tower_.storage() / "panorama" / "RGB" / (std::to_string(h.timestamp) + ".jxl");
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(read_file(file), std::string(parsed->jxl));
    const cv::Mat strip = as_mat(djxl_decode(file, dir_.path(), 3));
    ASSERT_EQ(strip.cols, kStops * kTileWidth);
    ASSERT_EQ(strip.rows, kTileHeight);

    // Stop 3 (90 deg) is centred at column 90 x 48 / 30 = 144: columns 120..167. Its
    // source: the RGB image of this lap taken at 90 deg (no later than the strip's).
    const auto evs = events(probe_);
    std::map<int, Json> by_heading;  // decidegrees -> this lap's RGB CamEvent
    for (const Json& e : evs)
        if (e.at("camera") == "RGB" && e.at("timestamp").get<UnixMs>() <= h.timestamp)
            by_heading[int(std::lround(e.at("heading").get<int>() / 300.0)) % kStops] = e;
    ASSERT_TRUE(by_heading.count(3) && by_heading.count(4)) << "no CamEvent at 90 or 120 deg";
    auto tile_of = [&](int stop) {
        const std::string rel = by_heading.at(stop).at("file");
        cv::Mat src = as_mat(djxl_decode(tower_.storage() / rel, dir_.path(), 3));  // as shown
        cv::Mat tile;
        cv::resize(src, tile, cv::Size(kTileWidth, kTileHeight), 0, 0, cv::INTER_AREA);
        return tile;
    };
    const cv::Mat placed = strip.colRange(120, 168);
    const double right = mad(placed, tile_of(3));
    const double neighbour = mad(placed, tile_of(4));
    // Here 3.1 (lossy coding of a 48 x 64 tile) against 9.0 for the next stop's frame:
    // a tile one stop off would exceed the bound.
    constexpr double kBound = 5.5;
    EXPECT_LT(right, kBound) << "stop 3's tile is not its frame (the next stop's: " << neighbour
                             << ")";
    EXPECT_GT(neighbour, kBound) << "the scene does not tell the stops apart";

    // NIR (not turned) has its own: 160 x 64 / 120 = 85 px per tile.
    const auto nir = probe_.wait_for([](const Received& r) { return is_panorama(r, "NIR"); }, 10s);
    ASSERT_TRUE(nir) << tower_.log();
    const auto nir_parsed = parse_panorama_payload(nir->payload, error);
    ASSERT_TRUE(nir_parsed) << error;
    EXPECT_EQ(nir_parsed->header.width, std::uint32_t{kStops * 85});

    // Retained: a station that connects later gets it at once.
    MqttProbe late;
    late.connect(broker_.uri());
    late.subscribe(topic("Panorama/RGB"));
    const auto kept = late.wait_for([](const Received& r) { return r.retained; }, 5s);
    ASSERT_TRUE(kept);

    const auto s = wait_status(
        probe_, [](const Json& j) { return j.at("counters").at("panoramas_saved") >= 2; });
    ASSERT_TRUE(s) << "Status never counted the two panoramas";
    EXPECT_EQ(s->at("counters").at("panoramas_failed"), 0);

    // firegimbalctl panorama: the retained strip as PNG.
    const fs::path png = dir_.path() / "rgb.png";
    const CtlRun r = ctl({"panorama", "--camera", "RGB", "-o", png.string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("wrote " + png.string() + ": camera RGB"), std::string::npos)
        << r.output;
    // Read back with libpng itself (OpenCV's imgcodecs would load GDAL, whose own mutexes
    // ThreadSanitizer reports).
    png_image read{};
    read.version = PNG_IMAGE_VERSION;
    ASSERT_NE(png_image_begin_read_from_file(&read, png.string().c_str()), 0) << read.message;
    EXPECT_EQ(read.width, static_cast<png_uint_32>(kStops * kTileWidth));
    EXPECT_EQ(read.height, static_cast<png_uint_32>(kTileHeight));
    EXPECT_EQ(PNG_IMAGE_SAMPLE_CHANNELS(read.format), 3u) << "not an RGB PNG";
    png_image_free(&read);
    tower_.stop();
}

TEST_F(PanoramaE2E, FiregimbalctlPanoramaFailsClearlyWhenNoneIsRetained) {
    const fs::path png = dir_.path() / "none.png";
    const CtlRun r = ctl({"panorama", "--camera", "RGB", "--timeout", "1", "-o", png.string()});
    EXPECT_EQ(r.exit_code, 75) << r.output;
    EXPECT_NE(r.output.find("no panorama of camera RGB retained for tower T01 within 1 s"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(png));
    const CtlRun usage = ctl({"panorama"});
    EXPECT_EQ(usage.exit_code, 64) << usage.output;
    EXPECT_NE(usage.output.find("panorama needs -o FILE.png"), std::string::npos) << usage.output;
    const CtlRun jpeg = ctl({"panorama", "-o", (dir_.path() / "p.jpg").string()});
    EXPECT_EQ(jpeg.exit_code, 64) << jpeg.output;
    EXPECT_NE(jpeg.output.find("the file name must end in .png"), std::string::npos) << jpeg.output;
}

}  // namespace
}  // namespace fg::test
