// The control loop's timer lateness (core/loop_lag) and its Status block `loop`.
#include "core/loop_lag.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/messages.hpp"
#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using test::at;

TEST(LoopLagMeter, EachProbeIsLateByTheTimeBetweenItsDueAndItsRun) {
    LoopLagMeter m;
    m.on_probe(at(100), at(103));
    EXPECT_DOUBLE_EQ(m.lag().last_ms, 3.0);
    m.on_probe(at(200), at(200));
    EXPECT_DOUBLE_EQ(m.lag().last_ms, 0.0);
    EXPECT_EQ(m.lag().samples, 2u);
}

TEST(LoopLagMeter, TheMaximumIsKeptAfterTheLoopIsPromptAgain) {
    LoopLagMeter m;
    m.on_probe(at(100), at(100) + std::chrono::microseconds(1500));
    m.on_probe(at(200), at(1450));  // a handler blocked the loop for over a second
    m.on_probe(at(1550), at(1551));
    EXPECT_DOUBLE_EQ(m.lag().max_ms, 1250.0);
    EXPECT_DOUBLE_EQ(m.lag().last_ms, 1.0);
}

TEST(LoopLagMeter, AProbeThatRanBeforeItWasDueCountsAsZeroNotNegative) {
    LoopLagMeter m;
    m.on_probe(at(100), at(90));
    EXPECT_DOUBLE_EQ(m.lag().last_ms, 0.0);
    EXPECT_DOUBLE_EQ(m.lag().max_ms, 0.0);
}

TEST(LoopLagStatus, StatusEndsWithTheLoopBlockOfTheLatestAndLargestLateness) {
    StatusReport s;
    s.loop.last_ms = 0.25;
    s.loop.max_ms = 812.5;
    const auto j = nlohmann::json::parse(to_json(s));
    ASSERT_TRUE(j.contains("loop"));
    EXPECT_DOUBLE_EQ(j["loop"]["lag_ms"].get<double>(), 0.25);
    EXPECT_DOUBLE_EQ(j["loop"]["lag_max_ms"].get<double>(), 812.5);
}

}  // namespace
}  // namespace fg
