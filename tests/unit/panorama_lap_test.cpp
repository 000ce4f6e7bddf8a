// core/panorama_lap: when a camera's lap of the sweep plan is complete
// (docs/delivery.md "Panorama").

#include "core/panorama_lap.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

TEST(PanoramaLap, TheLastStopsTileCompletesTheLap) {
    PanoramaLap lap(4);
    EXPECT_EQ(lap.on_tile(0), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(1), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(2), LapStep::Keep);
    EXPECT_EQ(lap.collected(), 3u);
    EXPECT_EQ(lap.on_tile(3), LapStep::KeepThenCompose);
    EXPECT_EQ(lap.collected(), 0u);
    // The next lap starts at the first stop.
    EXPECT_EQ(lap.on_tile(0), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(1), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(2), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(3), LapStep::KeepThenCompose);
}

TEST(PanoramaLap, ATileForAnEarlierStopComposesTheLapWhoseLastStopWasSkipped) {
    PanoramaLap lap(4);
    lap.on_tile(0);
    lap.on_tile(1);
    lap.on_tile(2);  // stop 3 not reached (or the camera was offline)
    EXPECT_EQ(lap.on_tile(0), LapStep::ComposeThenKeep);
    EXPECT_EQ(lap.collected(), 1u);  // the new lap holds stop 0
    EXPECT_EQ(lap.on_tile(1), LapStep::Keep);
}

TEST(PanoramaLap, AStartInTheMiddleOfThePlanStillEndsAtTheLastStop) {
    PanoramaLap lap(4);
    EXPECT_EQ(lap.on_tile(2), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(3), LapStep::KeepThenCompose);  // a partial first lap
    EXPECT_EQ(lap.on_tile(0), LapStep::Keep);
}

TEST(PanoramaLap, RepeatCapturesAtAStopReplaceItsTileAndAtTheLastStopAreDropped) {
    PanoramaLap lap(3);  // [sweep] captures = 2
    EXPECT_EQ(lap.on_tile(0), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(0), LapStep::Keep);
    EXPECT_EQ(lap.collected(), 1u);
    EXPECT_EQ(lap.on_tile(1), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(1), LapStep::Keep);
    EXPECT_EQ(lap.on_tile(2), LapStep::KeepThenCompose);
    EXPECT_EQ(lap.on_tile(2), LapStep::Drop);  // belongs to the lap just composed
    EXPECT_EQ(lap.on_tile(0), LapStep::Keep);  // not a wrap: nothing is collected
    EXPECT_EQ(lap.collected(), 1u);
}

TEST(PanoramaLap, AOneStopPlanComposesEveryCapture) {
    PanoramaLap lap(1);
    EXPECT_EQ(lap.on_tile(0), LapStep::KeepThenCompose);
    EXPECT_EQ(lap.on_tile(0), LapStep::KeepThenCompose);
}

}  // namespace
}  // namespace fg
