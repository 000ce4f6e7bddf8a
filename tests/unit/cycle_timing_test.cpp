// The capture cycle's timing line (core/cycle_timing.hpp) with fake time: what it measures,
// and that the bench harness reads back exactly what the daemon wrote.
#include "core/cycle_timing.hpp"

#include <gtest/gtest.h>

#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;

const TimePoint t0 = TimePoint{} + 5000ms;

TEST(CycleTiming, OverheadIsStationaryToKeptFramesEnqueuedMinusTheSettleWaits) {
    CycleTiming timing;
    timing.on_first_trigger(7, t0, t0 + 250us, 1765572000123456);
    const auto r = timing.on_finished(7, t0 + 812ms, 800ms);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->cycle, 7u);
    EXPECT_DOUBLE_EQ(r->reaction_ms, 0.25);
    EXPECT_EQ(r->trigger_unix_us, 1765572000123456);
    EXPECT_DOUBLE_EQ(r->enqueued_ms, 812.0);
    EXPECT_DOUBLE_EQ(r->settle_waits_ms, 800.0);
    EXPECT_DOUBLE_EQ(r->overhead_ms, 12.0);
}

TEST(CycleTiming, ACycleWhoseFirstTriggerWasNotSeenHasNoRecord) {
    CycleTiming timing;
    EXPECT_FALSE(timing.on_finished(3, t0, 0ms));
    timing.on_first_trigger(4, t0, t0, 1);
    EXPECT_FALSE(timing.on_finished(3, t0 + 1ms, 0ms));  // another cycle's end
    EXPECT_TRUE(timing.on_finished(4, t0 + 1ms, 0ms));
    EXPECT_FALSE(timing.on_finished(4, t0 + 2ms, 0ms));  // reported once
}

TEST(CycleTiming, TheLogLineReadsBackAsWrittenInsideAWholeLogLine) {
    CycleTimingRecord r{17, 0.041, 1765572000123456, 3.412, 3.412, 0.0};
    const std::string line =
        "2026-12-18T12:00:00.123 debug " + format_cycle_timing(r) + " (trailing text)";
    const auto back = parse_cycle_timing(line);
    ASSERT_TRUE(back) << line;
    EXPECT_EQ(back->cycle, 17u);
    EXPECT_DOUBLE_EQ(back->reaction_ms, 0.041);
    EXPECT_EQ(back->trigger_unix_us, 1765572000123456);
    EXPECT_DOUBLE_EQ(back->overhead_ms, 3.412);
    EXPECT_DOUBLE_EQ(back->settle_waits_ms, 0.0);
}

TEST(CycleTiming, OtherLogLinesAreNotTimingLines) {
    EXPECT_FALSE(parse_cycle_timing("2026-12-18T12:00:00.123 info cycle 3: aborted"));
    EXPECT_FALSE(parse_cycle_timing("cycle 3 timing: reaction x ms"));
    EXPECT_FALSE(parse_cycle_timing(""));
}

}  // namespace
}  // namespace fg
