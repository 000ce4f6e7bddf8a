// The stationary rule (core/stationary_rule) and its arrival part inside CaptureCycle:
// a kd move counts as arrived only near its heading, because a controller that has not
// started the move yet reports the old heading at rest.
#include "core/stationary_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/capture_cycle.hpp"
#include "core/cycle_messages.hpp"
#include "core/heading_spread.hpp"
#include "tests/support/cycle_fixtures.hpp"
#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using test::at;
using test::one_trigger_cycles;
using test::stationary_at;

CycleSettings three_samples() {
    CycleSettings s = one_trigger_cycles();
    s.stable_samples = 3;
    s.heading_tolerance_deg = 0.2;
    s.arrival_tolerance_deg = 1.0;
    return s;
}

bool kept_trigger_in(const Actions& actions) {
    for (const auto& a : actions)
        if (const auto* t = std::get_if<action::Trigger>(&a); t && t->tag.keep) return true;
    return false;
}

std::string abort_reason(const Actions& actions) {
    for (const auto& a : actions)
        if (const auto* ab = std::get_if<action::CycleAborted>(&a)) return ab->reason;
    return "";
}

TEST(StationaryRule, CircularDistanceIsTheSmallerAngleAroundTheCircle) {
    EXPECT_NEAR(circular_distance_deg(359.9, 0.1), 0.2, 1e-9);
    EXPECT_NEAR(circular_distance_deg(0.1, 359.9), 0.2, 1e-9);
    EXPECT_NEAR(circular_distance_deg(10.0, 190.0), 180.0, 1e-9);
    EXPECT_NEAR(circular_distance_deg(90.0, 100.5), 10.5, 1e-9);
}

TEST(StationaryRule, AtRestAwayFromTheCommandedHeadingIsNotStationary) {
    const std::deque<double> still = {0.0, 0.0, 0.0};
    EXPECT_FALSE(is_stationary(still, stationary_at(0.0), 10.0, three_samples()));
    EXPECT_TRUE(is_stationary(still, stationary_at(0.0), std::nullopt, three_samples()))
        << "after p the daemon does not know the stop, so only stillness counts";
}

TEST(StationaryRule, AtRestWithinTheArrivalToleranceOfTheCommandedHeadingIsStationary) {
    const std::deque<double> still = {9.1, 9.1, 9.1};
    EXPECT_TRUE(is_stationary(still, stationary_at(9.1), 10.0, three_samples()));
    EXPECT_TRUE(is_stationary({359.5, 359.5, 359.5}, stationary_at(359.5), 0.4, three_samples()))
        << "measured around the circle";
    CycleSettings tight = three_samples();
    tight.arrival_tolerance_deg = 0.5;
    EXPECT_FALSE(is_stationary(still, stationary_at(9.1), 10.0, tight));
}

TEST(StationaryRule, TheOtherThreeRulesStillApplyAtTheCommandedHeading) {
    const CycleSettings s = three_samples();
    EXPECT_FALSE(is_stationary({10.0, 10.0}, stationary_at(10.0), 10.0, s)) << "two samples";
    EXPECT_FALSE(is_stationary({10.0, 10.5, 10.0}, stationary_at(10.0), 10.0, s)) << "spread";
    MotorTelemetry moving = stationary_at(10.0);
    moving.is_moving = 0;
    EXPECT_FALSE(is_stationary({10.0, 10.0, 10.0}, moving, 10.0, s)) << "is_moving";
}

TEST(StationaryRule, AHeadingsPlanWaitsUntilTheControllerHasReallyMovedThere) {
    CycleSettings s = three_samples();
    s.plan.kind = SweepKind::Headings;
    SweepStop first;
    first.heading_deg = 10.0;
    SweepStop second;
    second.heading_deg = 100.0;
    s.plan.stops = {first, second};
    CaptureCycle cc(s);
    cc.on_telemetry(stationary_at(0.0), at(0));
    cc.start(ControlMode::Sweep, std::nullopt, at(0));  // sends kd10
    // The controller has not started: at rest where it was, well past the stop delay.
    for (long t = 150; t <= 400; t += 50)
        EXPECT_FALSE(kept_trigger_in(cc.on_telemetry(stationary_at(0.0), at(t)))) << t;
    EXPECT_FALSE(kept_trigger_in(cc.on_tick(at(450))));
    cc.on_telemetry(stationary_at(10.0), at(500));
    cc.on_telemetry(stationary_at(10.0), at(550));
    const Actions arrived = cc.on_telemetry(stationary_at(10.0), at(600));
    ASSERT_TRUE(kept_trigger_in(arrived));
    const auto& tag = std::get<action::Trigger>(arrived.front()).tag;
    EXPECT_DOUBLE_EQ(tag.heading_deg, 10.0);
}

TEST(StationaryRule, AStopTimeoutAwayFromTheCommandedHeadingNamesIt) {
    CycleSettings s = three_samples();
    s.stop_timeout = Millis(1000);
    CaptureCycle cc(s);
    cc.on_telemetry(stationary_at(0.0), at(0));
    cc.start(ControlMode::Point, 100.0, at(0));
    for (long t = 150; t < 1000; t += 50)
        cc.on_telemetry(stationary_at(0.0), at(t));
    const std::string reason = abort_reason(cc.on_tick(at(1000)));
    EXPECT_EQ(reason,
              "stop timeout: gimbal not stationary at the commanded 100.00 deg 1000 ms after the "
              "stop request (last heading 0.00 deg, is_moving=1)");
}

TEST(StationaryRule, AnArrivalToleranceOutsideItsRangeIsRefused) {
    for (double bad : {0.0, -1.0, 180.5, std::nan("")}) {
        CycleSettings s = three_samples();
        s.arrival_tolerance_deg = bad;
        try {
            (void)validated_cycle_settings(s);
            ADD_FAILURE() << bad << " was accepted";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("arrival_tolerance_deg must be in (0, 180]"),
                      std::string::npos)
                << e.what();
        }
    }
}

}  // namespace
}  // namespace fg
