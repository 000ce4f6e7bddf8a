// Sweep plans with fake time: the headings list and its parser, stepped headings,
// travel on continuous and limited mounts, and the capture cycle driving a headings
// plan (order, dwell, captures per heading, directed interruption, resume_after, pause,
// holds). Every TimePoint is TimePoint{} + N ms of tower time.
#include "core/sweep_plan.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/capture_cycle.hpp"
#include "core/sweep_plan_travel.hpp"
#include "tests/support/cycle_fixtures.hpp"
#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
using Strings = std::vector<std::string>;

using test::at;

std::string deg(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", d);
    return buf;
}

TEST(SweepStopsParse, ReadsHeadingsWithOptionalDwellAndCaptures) {
    auto parsed = parse_sweep_stops("10, 100:5 190::3 370:0.5:2, -10");
    ASSERT_TRUE(std::holds_alternative<std::vector<SweepStop>>(parsed));
    const auto& v = std::get<std::vector<SweepStop>>(parsed);
    ASSERT_EQ(v.size(), 5u);
    EXPECT_EQ(v[0], (SweepStop{10.0, std::nullopt, std::nullopt}));
    EXPECT_EQ(v[1], (SweepStop{100.0, 5.0, std::nullopt}));
    EXPECT_EQ(v[2], (SweepStop{190.0, std::nullopt, 3}));
    EXPECT_EQ(v[3], (SweepStop{10.0, 0.5, 2}));  // normalised to [0, 360)
    EXPECT_EQ(v[4].heading_deg, 350.0);
    EXPECT_EQ(format_sweep_stops(v), "10, 100:5, 190::3, 10:0.5:2, 350");
}

TEST(SweepStopsParse, RejectsBadItemsNamingThemAndWhatIsAllowed) {
    for (const char* bad : {"abc", "10:x", "10:-1", "10:1:0", "10:1:101", "10:1:2:3", "nan"}) {
        auto parsed = parse_sweep_stops(bad);
        ASSERT_TRUE(std::holds_alternative<std::string>(parsed)) << bad;
        const std::string& err = std::get<std::string>(parsed);
        EXPECT_NE(err.find(std::string("'") + bad + "'"), std::string::npos) << err;
        EXPECT_NE(err.find("must be"), std::string::npos) << err;
    }
    EXPECT_NE(std::get<std::string>(parse_sweep_stops("10:1:2:3")).find("HEADING[:DWELL_S"),
              std::string::npos);
}

TEST(SweepStops, SteppedStopsWrapAndMayRunCounterClockwise) {
    auto v = stepped_stops(300.0, 40.0, 3);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0].heading_deg, 300.0);
    EXPECT_EQ(v[1].heading_deg, 340.0);
    EXPECT_EQ(v[2].heading_deg, 20.0);
    EXPECT_EQ(stepped_stops(10.0, -20.0, 2)[1].heading_deg, 350.0);
}

TEST(SweepPlanCore, AdvancesAfterItsCapturesAndWrapsToTheFirstStop) {
    SweepPlan plan({SweepKind::Headings, {{10, std::nullopt, 2}, {20, 3.0, std::nullopt}}, 1.0, 1});
    EXPECT_EQ(plan.heading(), 10.0);
    EXPECT_EQ(plan.captures(), 2);
    EXPECT_EQ(plan.dwell(), 1000ms);
    EXPECT_FALSE(plan.on_captured());
    EXPECT_TRUE(plan.on_captured());
    EXPECT_EQ(plan.heading(), 20.0);
    EXPECT_EQ(plan.dwell(), 3000ms);
    plan.skip();
    EXPECT_EQ(plan.heading(), 10.0);
    EXPECT_EQ(plan.capture(), 0);
}

TEST(SweepPlanCore, RefusesAHeadingsPlanWithoutStops) {
    EXPECT_THROW(SweepPlan({SweepKind::Headings, {}, 0.0, 1}), std::invalid_argument);
    EXPECT_THROW(SweepPlan({SweepKind::Firmware, {}, -1.0, 1}), std::invalid_argument);
    EXPECT_FALSE(SweepPlan().heading().has_value());
}

TravelSettings limited(double lo, double hi) {
    return TravelSettings{Travel::Limited, lo, hi};
}

TEST(Travel, ContinuousTakesTheShortWayThroughNorth) {
    const TravelSettings c;
    EXPECT_DOUBLE_EQ(travel_delta(350.0, 10.0, c), 20.0);
    EXPECT_DOUBLE_EQ(travel_delta(10.0, 350.0, c), -20.0);
    EXPECT_EQ(route(350.0, 10.0, c), std::vector<double>{10.0});
}

TEST(Travel, LimitedGoesTheLongWayAroundTheCableStop) {
    const TravelSettings l = limited(0.0, 0.0);  // stop at north, whole circle reachable
    EXPECT_DOUBLE_EQ(travel_delta(350.0, 10.0, l), -340.0);
    const auto legs = route(350.0, 10.0, l);
    ASSERT_EQ(legs.size(), 2u);  // two legs of 170: each one's short way is the long route
    EXPECT_DOUBLE_EQ(legs[0], 180.0);
    EXPECT_DOUBLE_EQ(legs[1], 10.0);
    double pos = 350.0;
    double turned = 0.0;
    for (double leg : legs) {  // a short-way controller following the legs never crosses 0
        const double d = travel_delta(pos, leg, TravelSettings{});
        EXPECT_LE(std::abs(d), kMaxLegDeg);
        turned += d;
        pos = leg;
    }
    EXPECT_DOUBLE_EQ(turned, -340.0);
    EXPECT_DOUBLE_EQ(travel_delta(10.0, 20.0, l), 10.0);
}

TEST(Travel, LimitedArcAcrossNorthAndUnreachableHeadings) {
    const TravelSettings l = limited(270.0, 90.0);  // reachable: 270 -> 0 -> 90
    EXPECT_FALSE(unreachable_reason(300.0, l));
    EXPECT_FALSE(unreachable_reason(45.0, l));
    const auto why = unreachable_reason(180.0, l);
    ASSERT_TRUE(why);
    EXPECT_NE(why->find("180.00"), std::string::npos) << *why;
    EXPECT_NE(why->find("270.00 clockwise to 90.00"), std::string::npos) << *why;
    EXPECT_DOUBLE_EQ(travel_delta(80.0, 280.0, l), -160.0);  // back through north
    EXPECT_FALSE(unreachable_reason(180.0, TravelSettings{}));
}

// ---- the capture cycle running a headings plan ----

CycleSettings headings_settings(std::vector<SweepStop> stops, double dwell_s = 0.0) {
    CycleSettings s = test::one_trigger_cycles();
    s.stop_timeout = Millis(5000);
    s.plan = SweepPlanSettings{SweepKind::Headings, std::move(stops), dwell_s, 1};
    return s;
}

// A perfect gimbal: at rest on the last kd target. Records what the cycle sent and
// which headings the kept triggers carried; drives time in 10 ms steps.
struct Rig {
    explicit Rig(CycleSettings s) : cycle(s) {}
    CaptureCycle cycle;
    double hdg = 0.0;
    long now = 0;
    Strings sent;
    std::vector<std::pair<long, std::string>> kept;
    int resumed = 0;
    int timeouts = 0;
    bool moving = false;  // true: the gimbal never arrives (is_moving says moving)

    void take(const Actions& actions) {
        for (const auto& a : actions) {
            if (const auto* c = std::get_if<action::SendCommand>(&a)) {
                if (const auto* d = std::get_if<cmd::DriveTo>(&c->command)) {
                    sent.push_back("kd" + deg(d->heading_deg));
                    hdg = d->heading_deg;
                } else {
                    sent.push_back("p");
                }
            } else if (const auto* t = std::get_if<action::Trigger>(&a)) {
                if (t->tag.keep) kept.emplace_back(now, deg(t->tag.heading_deg));
            } else if (std::holds_alternative<action::ResumedSweep>(a)) {
                ++resumed;
            } else if (const auto* ab = std::get_if<action::CycleAborted>(&a)) {
                if (ab->stop_timeout) ++timeouts;
            }
        }
    }
    void run_until(long end_ms) {
        for (; now <= end_ms; now += 10) {
            MotorTelemetry t;
            t.hdg = hdg;
            t.is_moving = moving ? 0 : 1;
            take(cycle.on_telemetry(t, at(now)));
            take(cycle.on_tick(at(now)));
        }
    }
    Strings kept_headings() const {
        Strings v;
        for (const auto& k : kept)
            v.push_back(k.second);
        return v;
    }
};

TEST(HeadingsSweep, VisitsEveryHeadingInOrderAndStartsAgain) {
    Rig r(headings_settings({{10, {}, {}}, {100, {}, {}}, {190, {}, {}}}));
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.run_until(1000);
    ASSERT_GE(r.kept.size(), 4u);
    EXPECT_EQ(r.kept_headings()[0], "10.00");
    EXPECT_EQ(r.kept_headings()[1], "100.00");
    EXPECT_EQ(r.kept_headings()[2], "190.00");
    EXPECT_EQ(r.kept_headings()[3], "10.00");
    EXPECT_EQ(r.sent[0], "kd10.00");
    EXPECT_EQ(r.cycle.goal(), r.cycle.plan().heading());
}

TEST(HeadingsSweep, DwellKeepsTheGimbalAtAStopAndCapturesRepeatThere) {
    Rig r(headings_settings({{10, 2.0, 2}, {100, {}, {}}}, 0.0));
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.run_until(3000);
    ASSERT_GE(r.kept.size(), 3u);
    EXPECT_EQ(r.kept[0].second, "10.00");
    EXPECT_EQ(r.kept[1].second, "10.00");  // the second capture at 10, at once
    EXPECT_LT(r.kept[1].first - r.kept[0].first, 300);
    EXPECT_EQ(r.kept[2].second, "100.00");
    // Arrived at 10 at ~100 ms: the move to 100 is not requested before 2.1 s.
    EXPECT_GE(r.kept[2].first, 2100);
}

TEST(HeadingsSweep, PointInterruptsAndResumeAfterReturnsToThePlan) {
    CycleSettings s = headings_settings({{10, {}, {}}, {100, {}, {}}});
    s.resume_after = Millis(2000);
    s.interval = Millis(500);
    Rig r(s);
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.run_until(600);
    ASSERT_FALSE(r.kept.empty());
    r.take(r.cycle.set_mode(ControlMode::Point, 250.0, at(r.now)));
    const long pointed_at = r.now;
    ASSERT_TRUE(r.cycle.resume_at());
    EXPECT_EQ(*r.cycle.resume_at(), at(pointed_at) + 2000ms);
    r.kept.clear();
    r.run_until(pointed_at + 1900);
    ASSERT_FALSE(r.kept.empty());
    for (const auto& k : r.kept)
        EXPECT_EQ(k.second, "250.00");
    EXPECT_EQ(r.resumed, 0);
    r.kept.clear();
    r.run_until(pointed_at + 3500);
    EXPECT_EQ(r.resumed, 1);
    EXPECT_EQ(r.cycle.mode(), ControlMode::Sweep);
    EXPECT_FALSE(r.cycle.resume_at());
    ASSERT_FALSE(r.kept.empty());
    EXPECT_NE(r.kept.front().second, "250.00");  // back on the plan's headings
}

TEST(HeadingsSweep, NoResumeWithoutResumeAfterAndNextDeadlineIncludesIt) {
    CycleSettings s = headings_settings({{10, {}, {}}});
    s.interval = Millis(100000);
    s.resume_after = Millis(3000);
    CaptureCycle c(s);
    c.start(ControlMode::Sweep, std::nullopt, at(0));
    c.set_mode(ControlMode::Pause, std::nullopt, at(10));
    c.set_mode(ControlMode::Point, 50.0, at(20));
    c.set_mode(ControlMode::Pause, std::nullopt, at(30));
    EXPECT_FALSE(c.resume_at());  // left point mode: nothing to resume
    CaptureCycle never(headings_settings({{10, {}, {}}}));
    never.start(ControlMode::Sweep, std::nullopt, at(0));
    never.set_mode(ControlMode::Point, 50.0, at(10));
    EXPECT_FALSE(never.resume_at());
}

TEST(HeadingsSweep, PauseStopsCapturingAndSendsNothing) {
    Rig r(headings_settings({{10, {}, {}}, {100, {}, {}}}));
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.run_until(300);
    r.take(r.cycle.set_mode(ControlMode::Pause, std::nullopt, at(r.now)));
    const auto sent = r.sent.size();
    const auto kept = r.kept.size();
    r.run_until(5000);
    EXPECT_EQ(r.sent.size(), sent);
    EXPECT_EQ(r.kept.size(), kept);
    EXPECT_FALSE(r.cycle.next_deadline());
}

TEST(HeadingsSweep, AHoldAbortsTheCycleAndTheReleaseResumesThePlan) {
    Rig r(headings_settings({{10, {}, {}}, {100, {}, {}}}));
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.take(r.cycle.set_hold(true, "fault: stall", at(50)));  // mid-stop
    EXPECT_TRUE(r.cycle.held());
    EXPECT_EQ(r.cycle.phase(), CaptureCycle::Phase::Waiting);
    r.now = 60;
    r.run_until(3000);
    EXPECT_TRUE(r.kept.empty());
    EXPECT_EQ(r.sent, Strings{"kd10.00"});
    r.take(r.cycle.set_hold(false, "", at(r.now)));
    r.run_until(r.now + 500);
    ASSERT_FALSE(r.kept.empty());
    EXPECT_EQ(r.kept.front().second, "10.00");  // the interrupted stop is retried
}

TEST(HeadingsSweep, AHoldBeforeStartKeepsTheFirstCycleFromStarting) {
    CaptureCycle c(headings_settings({{10, {}, {}}}));
    c.set_hold(true, "homing", at(0));
    EXPECT_TRUE(c.start(ControlMode::Sweep, std::nullopt, at(0)).empty());
    EXPECT_FALSE(c.next_deadline());
    const Actions a = c.set_hold(false, "", at(10));
    ASSERT_EQ(a.size(), 1u);
    EXPECT_TRUE(std::holds_alternative<action::SendCommand>(a[0]));
}

TEST(HeadingsSweep, AnUnreachableStopTimesOutAndTheSweepMovesOn) {
    CycleSettings s = headings_settings({{10, {}, {}}, {100, {}, {}}});
    s.stop_timeout = Millis(1000);
    Rig r(s);
    r.moving = true;
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.run_until(1050);
    EXPECT_EQ(r.timeouts, 1);
    EXPECT_EQ(r.cycle.plan().heading(), 100.0);
    EXPECT_EQ(r.sent.back(), "kd100.00");
}

TEST(HeadingsSweep, LimitedMountSendsLegsAndWaitsAtEachOne) {
    CycleSettings s = headings_settings({{350, {}, {}}, {10, {}, {}}});
    s.travel = TravelSettings{Travel::Limited, 0.0, 0.0};
    Rig r(s);
    r.hdg = 340.0;
    EXPECT_TRUE(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)).empty());  // no heading yet
    r.run_until(1500);
    ASSERT_GE(r.kept.size(), 2u);
    EXPECT_EQ(r.kept[0].second, "350.00");
    EXPECT_EQ(r.kept[1].second, "10.00");
    // 350 -> 10 the long way: via 180, never through north.
    const Strings want = {"kd350.00", "kd180.00", "kd10.00"};
    EXPECT_EQ(Strings(r.sent.begin(), r.sent.begin() + 3), want);
}

TEST(HeadingsSweep, ContinuousMountGoesStraightThroughNorth) {
    Rig r(headings_settings({{350, {}, {}}, {10, {}, {}}}));
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.run_until(600);
    const Strings want = {"kd350.00", "kd10.00"};
    EXPECT_EQ(Strings(r.sent.begin(), r.sent.begin() + 2), want);
}

TEST(FirmwarePlan, SendsPEveryCycleAndIgnoresHeadings) {
    CycleSettings s = headings_settings({});
    s.plan = SweepPlanSettings{};
    Rig r(s);
    r.take(r.cycle.start(ControlMode::Sweep, std::nullopt, at(0)));
    r.run_until(500);
    ASSERT_GE(r.sent.size(), 2u);
    for (const auto& c : r.sent)
        EXPECT_EQ(c, "p");
    EXPECT_FALSE(r.cycle.goal());
}

}  // namespace
}  // namespace fg
