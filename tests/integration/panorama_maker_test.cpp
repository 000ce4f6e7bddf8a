// io/panorama_maker against the real decoder: a lap of a 12-stop plan becomes one strip,
// saved as <root>/panorama/<camera>/<ms>.jxl, that `djxl` decodes 12 tiles wide with
// each stop's frame at its heading (as displayed: the stored rotation applied); only
// panorama_keep strips are kept; frames away from the stops and firmware plans make none.

#include "io/panorama_maker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/panorama_message.hpp"
#include "tests/support/djxl.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;

constexpr std::uint32_t kW = 160;  // sensor; shown 120 x 160 when turned
constexpr std::uint32_t kH = 120;
constexpr std::uint32_t kTileHeight = 64;
constexpr UnixMs kT0 = 1765572000000;

std::vector<double> twelve_stops() {
    std::vector<double> s;
    for (int i = 0; i < 12; ++i)
        s.push_back(30.0 * i);
    return s;
}

// Stop i's frame: one grey level per stop, its sensor columns right of the middle a
// brighter level (after Rotation::Ccw90: the displayed top half).
std::uint8_t level(std::size_t stop) {
    return static_cast<std::uint8_t>(10 + 15 * stop);
}

Frame frame_for(std::size_t stop, Rotation rot, UnixMs ms) {
    Frame f;
    f.camera = "NIR";
    f.format = PixelFormat::Mono8;
    f.width = kW;
    f.height = kH;
    f.rotate = rot;
    f.tag.heading_deg = 30.0 * static_cast<double>(stop) + 0.3;  // the gimbal is never exact
    f.tag.unix_ms = ms;
    std::vector<std::uint8_t> px(std::size_t{kW} * kH);
    for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x)
            px[std::size_t{y} * kW + x] =
                static_cast<std::uint8_t>(level(stop) + (x >= kW / 2 ? 60 : 0));
    f.pixels = PixelBuffer(std::move(px));
    return f;
}

SavedFrame saved_of(const Frame& f) {
    SavedFrame s;
    s.camera = f.camera;
    s.unix_ms = f.tag.unix_ms;
    s.heading_deg = f.tag.heading_deg;
    s.relative_path = f.camera + "/" + std::to_string(f.tag.unix_ms) + ".jxl";
    return s;
}

PanoramaSettings settings(std::size_t keep = 48) {
    return PanoramaSettings{true, kTileHeight, keep, twelve_stops()};
}

// Mean of the decoded strip's columns [x0, x0 + w) over rows [y0, y1).
double mean(const test::Pnm& img, std::uint32_t x0, std::uint32_t w, std::uint32_t y0,
            std::uint32_t y1) {
    double sum = 0;
    for (std::uint32_t y = y0; y < y1; ++y)
        for (std::uint32_t x = x0; x < x0 + w; ++x)
            sum += img.pixels[(std::size_t{y} * img.width + (x % img.width))];
    return sum / (double(w) * (y1 - y0));
}

std::size_t jxl_files(const fs::path& folder) {
    std::size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec))
        n += e.path().extension() == ".jxl";
    return n;
}

class PanoramaMakerTest : public ::testing::Test {
  protected:
    // Offers one lap, stop 0 to 11; returns what the last stop's frame made.
    std::optional<MadePanorama> lap(PanoramaMaker& maker, UnixMs start, Rotation rot) {
        std::optional<MadePanorama> made;
        for (std::size_t i = 0; i < 12; ++i) {
            const Frame f = frame_for(i, rot, start + static_cast<UnixMs>(i));
            made = maker.offer(f, saved_of(f));
            if (i < 11) {
                EXPECT_FALSE(made) << "a strip before the lap was complete, at stop " << i;
            }
        }
        return made;
    }

    test::TempDir dir_{"fg-panorama"};
};

TEST_F(PanoramaMakerTest, ALapOfTwelveStopsIsOneStripTwelveTilesWideWithEachTileAtItsHeading) {
    PanoramaMaker maker(dir_.path(), settings());
    const auto made = lap(maker, kT0, Rotation::Ccw90);
    ASSERT_TRUE(made);
    ASSERT_EQ(made->error, "");
    const std::uint32_t tile_w = 48;  // shown 120 x 160 -> 48 x 64
    EXPECT_EQ(made->width, 12 * tile_w);
    EXPECT_EQ(made->height, kTileHeight);
    EXPECT_EQ(made->tiles, 12u);
    EXPECT_EQ(made->lap, 1u);
    EXPECT_EQ(made->unix_ms, kT0 + 11);  // the newest tile's
    EXPECT_EQ(made->relative_path, "panorama/NIR/" + std::to_string(kT0 + 11) + ".jxl");
    const fs::path file = dir_.path() / made->relative_path;
    ASSERT_TRUE(fs::exists(file));

    std::string error;
    const auto parsed = parse_panorama_payload(made->payload, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->header.camera, "NIR");
    EXPECT_EQ(parsed->header.width, made->width);
    EXPECT_EQ(parsed->header.stops, twelve_stops());
    EXPECT_EQ(parsed->header.lap, 1u);
    EXPECT_EQ(fs::file_size(file), parsed->jxl.size());  // the payload carries the saved file

    const test::Pnm img = test::djxl_decode(file, dir_.path(), 1);
    ASSERT_EQ(img.width, 12 * tile_w);
    ASSERT_EQ(img.height, kTileHeight);
    for (std::size_t i = 0; i < 12; ++i) {
        SCOPED_TRACE("stop " + std::to_string(i));
        // Centred at heading x (48 / 30) px: stop i covers [48 i - 24, 48 i + 24).
        const std::uint32_t left = (12 * tile_w + 48 * std::uint32_t(i) - 24) % (12 * tile_w);
        // Inset by 3 px: lossy coding blurs the edges between tiles.
        const double top = mean(img, left + 3, tile_w - 6, 3, kTileHeight / 2 - 3);
        const double bottom = mean(img, left + 3, tile_w - 6, kTileHeight / 2 + 3, kTileHeight - 3);
        EXPECT_NEAR(top, level(i) + 60, 4.0);  // the sensor's right half, turned to the top
        EXPECT_NEAR(bottom, level(i), 4.0);
    }
}

TEST_F(PanoramaMakerTest, AStopThatHadNoFrameStaysBlackAndTheNextLapWrapsAtAnEarlierStop) {
    PanoramaMaker maker(dir_.path(), settings());
    for (std::size_t i : {0u, 1u, 2u, 4u, 5u}) {  // stop 3 skipped, the lap ends early
        const Frame f = frame_for(i, Rotation::None, kT0 + i);
        EXPECT_FALSE(maker.offer(f, saved_of(f)));
    }
    const Frame f = frame_for(0, Rotation::None, kT0 + 100);
    const auto made = maker.offer(f, saved_of(f));
    ASSERT_TRUE(made);
    ASSERT_EQ(made->error, "");
    EXPECT_EQ(made->tiles, 5u);
    EXPECT_EQ(made->unix_ms, kT0 + 5);  // stop 0 of the next lap is not in it
    const auto shown_w = static_cast<std::uint32_t>(std::lround(160.0 * kTileHeight / 120.0));
    EXPECT_EQ(made->width, 12 * shown_w);
    const test::Pnm img = test::djxl_decode(dir_.path() / made->relative_path, dir_.path(), 1);
    const std::uint32_t stop3 = 3 * shown_w - shown_w / 2;
    EXPECT_LT(mean(img, stop3 + 3, shown_w - 6, 3, kTileHeight - 3), 3.0);             // dark gap
    EXPECT_GT(mean(img, stop3 + shown_w + 3, shown_w - 6, 3, kTileHeight - 3), 50.0);  // stop 4
}

TEST_F(PanoramaMakerTest, OnlyTheNewestPanoramaKeepStripsOfACameraAreKept) {
    PanoramaMaker maker(dir_.path(), settings(2));
    for (int n = 0; n < 3; ++n)
        ASSERT_TRUE(lap(maker, kT0 + 1000 * n, Rotation::None));
    const fs::path folder = dir_.path() / "panorama" / "NIR";
    EXPECT_EQ(jxl_files(folder), 2u);
    EXPECT_FALSE(fs::exists(folder / (std::to_string(kT0 + 11) + ".jxl")));  // the first lap's
    EXPECT_TRUE(fs::exists(folder / (std::to_string(kT0 + 2011) + ".jxl")));
}

TEST_F(PanoramaMakerTest, FramesAwayFromTheStopsFirmwarePlansAndPanoramaFalseMakeNone) {
    PanoramaSettings uneven = settings();
    uneven.stops = {0, 30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 310};
    PanoramaMaker maker(dir_.path(), uneven);
    Frame away = frame_for(0, Rotation::None, kT0);
    away.tag.heading_deg = 335.0;  // 25 degrees from stop 11 (310), more than half of 10
    EXPECT_FALSE(maker.offer(away, saved_of(away)));
    maker.set(settings());
    EXPECT_TRUE(lap(maker, kT0 + 10, Rotation::None));  // the stray frame began no lap

    PanoramaSettings firmware = settings();
    firmware.stops.clear();
    maker.set(firmware);
    EXPECT_FALSE(lap(maker, kT0 + 100, Rotation::None));
    PanoramaSettings off = settings();
    off.enabled = false;
    maker.set(off);
    EXPECT_FALSE(lap(maker, kT0 + 200, Rotation::None));
    EXPECT_EQ(jxl_files(dir_.path() / "panorama" / "NIR"), 1u);
}

TEST_F(PanoramaMakerTest, AFrameWithoutItsPixelsIsAnErrorNotAnException) {
    PanoramaMaker maker(dir_.path(), settings());
    Frame broken = frame_for(0, Rotation::None, kT0);
    broken.pixels = PixelBuffer(std::vector<std::uint8_t>(10));
    const auto made = maker.offer(broken, saved_of(broken));
    ASSERT_TRUE(made);
    EXPECT_NE(made->error.find("no complete pixels"), std::string::npos) << made->error;
    EXPECT_TRUE(made->payload.empty());
}

}  // namespace
}  // namespace fg
