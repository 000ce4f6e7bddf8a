// core/panorama_layout: where each stop of a headings plan goes in the 360-degree strip
// (docs/delivery.md "Panorama").

#include "core/panorama_layout.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

std::vector<double> every(double step, int count, double start = 0.0) {
    std::vector<double> out;
    for (int i = 0; i < count; ++i)
        out.push_back(start + step * i);
    return out;
}

TEST(PanoramaLayout, TwelveStopsThirtyDegreesApartMakeAStripTwelveTilesWide) {
    const auto stops = every(30, 12);
    const PanoramaLayout l = panorama_layout(stops, {100, 64});
    EXPECT_DOUBLE_EQ(l.px_per_deg, 100.0 / 30.0);
    EXPECT_EQ(l.width, 1200u);
    EXPECT_EQ(l.height, 64u);
    ASSERT_EQ(l.left.size(), 12u);
    // Centred at heading x px_per_deg: stop 3 (90 deg) is centred at column 300.
    EXPECT_EQ(l.left[3], 250u);
    for (std::size_t i = 1; i < 12; ++i)
        EXPECT_EQ(l.left[i], 100 * i - 50) << i;
}

TEST(PanoramaLayout, TheTileAtZeroDegreesWrapsAcrossTheStripsEdge) {
    const PanoramaLayout l = panorama_layout(every(30, 12), {100, 64});
    EXPECT_EQ(l.left[0], 1150u);  // columns 1150..1199, then 0..49
}

TEST(PanoramaLayout, TheSmallestSpacingAroundTheCircleSetsTheScale) {
    // 350 and 10 are 20 degrees apart across 0; 100 and 200 are 100 apart.
    EXPECT_DOUBLE_EQ(panorama_spacing({100, 200, 350, 10}), 20.0);
    const PanoramaLayout l = panorama_layout({100, 200, 350, 10}, {40, 30});
    EXPECT_DOUBLE_EQ(l.px_per_deg, 2.0);
    EXPECT_EQ(l.width, 720u);
    EXPECT_EQ(l.left[1], 380u);  // 200 deg: centre 400
    EXPECT_EQ(l.left[3], 0u);    // 10 deg: centre 20
}

TEST(PanoramaLayout, UnevenSpacingLeavesGapsBetweenTheFartherStops) {
    const PanoramaLayout l = panorama_layout({0, 10, 90}, {50, 30});  // 5 px per degree
    EXPECT_EQ(l.width, 1800u);
    EXPECT_EQ(l.left[1] + 50, 75u);  // ends at 10.5 x 5 ... the 10 deg tile: 25..75
    EXPECT_EQ(l.left[2], 425u);      // 90 deg: 425..475, a gap from 75
}

TEST(PanoramaLayout, ASingleStopOrRepeatedHeadingsSpanTheWholeCircle) {
    EXPECT_DOUBLE_EQ(panorama_spacing({42}), 360.0);
    EXPECT_DOUBLE_EQ(panorama_spacing({42, 42}), 360.0);
    EXPECT_DOUBLE_EQ(panorama_spacing({0, 90, 90, 180, 270}), 90.0);
    const PanoramaLayout l = panorama_layout({42}, {80, 60});
    EXPECT_EQ(l.width, 80u);
}

TEST(PanoramaLayout, TheTileKeepsTheFramesAspectAtTheConfiguredHeight) {
    const auto stops = every(30, 12);
    // 2464 x 2056 turned 90 degrees: shown 2056 x 2464.
    EXPECT_EQ(panorama_tile_size(2056, 2464, 256, stops), (TileSize{214, 256}));  // 213.6
    EXPECT_EQ(panorama_tile_size(160, 120, 256, stops), (TileSize{341, 256}));    // 341.3
    EXPECT_EQ(panorama_tile_size(0, 120, 256, stops), (TileSize{}));
    EXPECT_EQ(panorama_tile_size(160, 120, 256, {}), (TileSize{}));
}

TEST(PanoramaLayout, AStripThatWouldPassTheMaximumWidthShrinksItsTiles) {
    const auto stops = every(1, 360);  // 360 tiles of 256 px would be 92 160 px wide
    const TileSize t = panorama_tile_size(256, 256, 256, stops);
    EXPECT_LT(t.height, 256u);
    EXPECT_EQ(t.width, t.height);  // the aspect is kept
    EXPECT_LE(panorama_layout(stops, t).width, kMaxPanoramaWidth);
    EXPECT_GT(panorama_layout(stops, t).width, kMaxPanoramaWidth - 360);
}

TEST(PanoramaLayout, AFrameBelongsToTheNearestStopWithinHalfTheSpacing) {
    const auto stops = every(30, 12);
    EXPECT_EQ(nearest_stop(stops, 0.4), 0u);
    EXPECT_EQ(nearest_stop(stops, 359.6), 0u);  // across 0 degrees
    EXPECT_EQ(nearest_stop(stops, 44.0), 1u);
    EXPECT_EQ(nearest_stop(stops, 46.0), 2u);
    EXPECT_EQ(nearest_stop(stops, 330.2), 11u);
    EXPECT_EQ(nearest_stop({0, 90}, 40.0), 0u);
    // With uneven stops, half the smallest spacing: 100 is 60 from 160 and 10 deg is half.
    EXPECT_EQ(nearest_stop({0, 20, 160}, 100.0), std::nullopt);
    EXPECT_EQ(nearest_stop({0, 20, 160}, 151.0), 2u);
    EXPECT_EQ(nearest_stop({}, 10.0), std::nullopt);
}

}  // namespace
}  // namespace fg
