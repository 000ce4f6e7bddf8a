// core/preview_geometry: the size a saved frame is shrunk to for [delivery] mode = preview.

#include "core/preview_geometry.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

TEST(PreviewGeometry, TheLongSideBecomesTheConfiguredSizeAndTheShortSideKeepsTheAspectRatio) {
    // The simulator's default sensor: 2464 x 2056 (landscape as the sensor sees it).
    EXPECT_EQ(preview_size(2464, 2056, 640), (PreviewSize{640, 534}));  // 534.03 rounds down
    EXPECT_EQ(preview_size(2056, 2464, 640), (PreviewSize{534, 640}));
    EXPECT_EQ(preview_size(1000, 500, 640), (PreviewSize{640, 320}));
}

TEST(PreviewGeometry, TheShortSideIsRoundedToTheNearestPixel) {
    EXPECT_EQ(preview_size(1000, 999, 100).height, 100u);  // 99.9
    EXPECT_EQ(preview_size(1000, 994, 100).height, 99u);   // 99.4
    EXPECT_EQ(preview_size(1000, 995, 100).height, 100u);  // 99.5 rounds up
}

TEST(PreviewGeometry, AVeryThinFrameKeepsAtLeastOnePixel) {
    EXPECT_EQ(preview_size(100000, 1, 640), (PreviewSize{640, 1}));
}

TEST(PreviewGeometry, ASquareFrameStaysSquare) {
    EXPECT_EQ(preview_size(2048, 2048, 640), (PreviewSize{640, 640}));
}

TEST(PreviewGeometry, AFrameNoLargerThanThePreviewIsNeverEnlarged) {
    EXPECT_EQ(preview_size(160, 120, 640), (PreviewSize{160, 120}));
    EXPECT_EQ(preview_size(640, 480, 640), (PreviewSize{640, 480}));
}

TEST(PreviewGeometry, AnEmptyFrameGivesNothingToMake) {
    EXPECT_EQ(preview_size(0, 100, 640), (PreviewSize{0, 0}));
    EXPECT_EQ(preview_size(100, 0, 640), (PreviewSize{0, 0}));
    EXPECT_EQ(preview_size(100, 100, 0), (PreviewSize{0, 0}));
}

TEST(PreviewGeometry, TheDisplayedSizeIsSwappedByTheStoredRotationLikeTheSavedFile) {
    const PreviewSize sensor = preview_size(2464, 2056, 640);
    EXPECT_EQ(displayed(sensor, Rotation::Ccw90), (PreviewSize{534, 640}));
    EXPECT_EQ(displayed(sensor, Rotation::None), (PreviewSize{640, 534}));
}

}  // namespace
}  // namespace fg
