// CaptureCycle with fake time: every TimePoint is TimePoint{} + N ms of tower time.
#include "core/capture_cycle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using Strings = std::vector<std::string>;

using test::at;
using test::ms_of;

MotorTelemetry tel(double hdg, int is_moving) {
    MotorTelemetry t;
    t.hdg = hdg;
    t.is_moving = is_moving;
    return t;
}

std::string deg(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", d);
    return buf;
}

// A compact, comparable spelling of one action: "p", "kd200.00", "trig 1/0 30.00",
// "keep 1/3 30.00" (the kept trigger), "fin 1", "abort 1".
std::string describe(const CaptureAction& a) {
    if (const auto* s = std::get_if<action::SendCommand>(&a)) {
        if (std::holds_alternative<cmd::Stop>(s->command)) return "p";
        if (const auto* d = std::get_if<cmd::DriveTo>(&s->command))
            return "kd" + deg(d->heading_deg);
        return "raw " + std::get<cmd::Raw>(s->command).line;
    }
    if (const auto* t = std::get_if<action::Trigger>(&a)) {
        return std::string(t->tag.keep ? "keep " : "trig ") + std::to_string(t->tag.cycle) + "/" +
               std::to_string(t->tag.index) + " " + deg(t->tag.heading_deg);
    }
    if (const auto* f = std::get_if<action::CycleFinished>(&a)) {
        return "fin " + std::to_string(f->cycle);
    }
    return "abort " + std::to_string(std::get<action::CycleAborted>(a).cycle);
}

Strings names(const Actions& actions) {
    Strings out;
    for (const auto& a : actions)
        out.push_back(describe(a));
    return out;
}

std::string abort_reason(const Actions& actions) {
    for (const auto& a : actions) {
        if (const auto* ab = std::get_if<action::CycleAborted>(&a)) return ab->reason;
    }
    return "";
}

CycleSettings settings() {
    CycleSettings s;
    s.interval = Millis(10000);
    s.settle_frames = 3;
    s.trigger_spacing = Millis(400);
    s.stationary_is_moving = 1;
    s.heading_tolerance_deg = 0.2;
    s.stable_samples = 3;
    s.stop_delay = Millis(100);
    s.stop_timeout = Millis(30000);
    return s;
}

// Feeds `count` samples at `hdg` every `step` ms from `from`; returns "ms action" lines.
Strings feed(CaptureCycle& cc, long from, int count, double hdg, int is_moving, long step = 50) {
    Strings out;
    for (int i = 0; i < count; ++i) {
        const long t = from + i * step;
        for (const auto& n : names(cc.on_telemetry(tel(hdg, is_moving), at(t)))) {
            out.push_back(std::to_string(t) + " " + n);
        }
    }
    return out;
}

// Calls on_tick at every deadline up to `until`; returns "ms action" lines.
Strings tick_through(CaptureCycle& cc, long until) {
    Strings out;
    while (auto d = cc.next_deadline()) {
        if (*d > at(until)) break;
        const Actions a = cc.on_tick(*d);
        for (const auto& n : names(a))
            out.push_back(std::to_string(ms_of(*d)) + " " + n);
        if (a.empty() && cc.next_deadline() == d) break;  // would spin: a test failure below
    }
    return out;
}

TEST(CaptureCycle, ModeNamesAreTheStatusStrings) {
    EXPECT_STREQ(to_string(ControlMode::Sweep), "sweep");
    EXPECT_STREQ(to_string(ControlMode::Point), "point");
    EXPECT_STREQ(to_string(ControlMode::Pause), "pause");
}

TEST(CaptureCycle, SweepModeRequestsStopWithP) {
    CaptureCycle cc(settings());
    EXPECT_EQ(names(cc.start(ControlMode::Sweep, std::nullopt, at(0))), Strings{"p"});
    EXPECT_EQ(cc.cycle(), 1u);
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Stopping);
}

TEST(CaptureCycle, PointModeRequestsStopWithDriveToTarget) {
    CaptureCycle cc(settings());
    EXPECT_EQ(names(cc.start(ControlMode::Point, 123.4, at(0))), Strings{"kd123.40"});
    EXPECT_EQ(cc.cycle(), 1u);
}

TEST(CaptureCycle, PointWithoutTargetHoldsTheLastTelemetryHeading) {
    CaptureCycle cc(settings());
    EXPECT_TRUE(cc.on_telemetry(tel(77.5, 1), at(0)).empty());  // not started: only recorded
    EXPECT_EQ(names(cc.start(ControlMode::Point, std::nullopt, at(10))), Strings{"kd77.50"});
    ASSERT_TRUE(cc.target().has_value());
    EXPECT_DOUBLE_EQ(*cc.target(), 77.5);
}

TEST(CaptureCycle, PointWithoutTargetOrTelemetryWaitsForTelemetry) {
    CaptureCycle cc(settings());
    EXPECT_TRUE(cc.start(ControlMode::Point, std::nullopt, at(0)).empty());
    EXPECT_EQ(cc.cycle(), 0u);
    EXPECT_FALSE(cc.next_deadline().has_value());  // nothing but telemetry can help
    EXPECT_TRUE(cc.on_tick(at(60000)).empty());
    EXPECT_EQ(names(cc.on_telemetry(tel(200.0, 1), at(61000))), Strings{"kd200.00"});
    EXPECT_EQ(cc.cycle(), 1u);
    // The sample that started the cycle predates the stop request: two more are not enough.
    EXPECT_TRUE(feed(cc, 61050, 2, 200.0, 1).empty());
    EXPECT_EQ(feed(cc, 61150, 1, 200.0, 1), Strings{"61150 trig 1/0 200.00"});
}

class Polarity : public ::testing::TestWithParam<int> {};

TEST_P(Polarity, TriggersOnlyWhenIsMovingMeansStationary) {
    const int still = GetParam();
    CycleSettings s = settings();
    s.stationary_is_moving = still;
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    // Perfectly steady headings, but the flag says moving: no trigger, for 20 s.
    EXPECT_TRUE(feed(cc, 50, 400, 30.0, 1 - still).empty());
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Stopping);
    // The window already holds steady headings: the first sample flagged still triggers.
    EXPECT_EQ(feed(cc, 20050, 1, 30.0, still), Strings{"20050 trig 1/0 30.00"});
}

INSTANTIATE_TEST_SUITE_P(CaptureCycle, Polarity, ::testing::Values(0, 1));

TEST(CaptureCycle, OnlySamplesAfterTheStopRequestCount) {
    CaptureCycle cc(settings());
    EXPECT_TRUE(feed(cc, 850, 3, 30.0, 1).empty());  // steady, but before the stop request
    cc.start(ControlMode::Sweep, std::nullopt, at(1000));
    EXPECT_TRUE(cc.on_tick(at(1100)).empty());
    EXPECT_TRUE(feed(cc, 1120, 2, 30.0, 1, 20).empty());
    EXPECT_EQ(feed(cc, 1160, 1, 30.0, 1), Strings{"1160 trig 1/0 30.00"});
}

TEST(CaptureCycle, SampleOutsideToleranceResetsStability) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(cc, 200, 1, 10.0, 1).empty());
    EXPECT_TRUE(feed(cc, 250, 1, 10.1, 1).empty());
    EXPECT_TRUE(feed(cc, 300, 1, 10.5, 1).empty());  // 0.5 from 10.0: not stable
    EXPECT_TRUE(feed(cc, 350, 1, 10.5, 1).empty());  // 10.1 still in the window
    EXPECT_EQ(feed(cc, 400, 1, 10.5, 1), Strings{"400 trig 1/0 10.50"});
}

TEST(CaptureCycle, HeadingsExactlyAtToleranceAreStable) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(cc, 200, 1, 10.0, 1).empty());
    EXPECT_TRUE(feed(cc, 250, 1, 10.2, 1).empty());
    EXPECT_EQ(feed(cc, 300, 1, 10.1, 1), Strings{"300 trig 1/0 10.10"});
}

TEST(CaptureCycle, HeadingToleranceIsCircular) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(cc, 200, 1, 359.95, 1).empty());
    EXPECT_TRUE(feed(cc, 250, 1, 0.05, 1).empty());
    EXPECT_EQ(feed(cc, 300, 1, 0.0, 1), Strings{"300 trig 1/0 0.00"});

    CaptureCycle east_first(settings());  // the wrap in the other direction
    east_first.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(east_first, 200, 1, 0.05, 1).empty());
    EXPECT_TRUE(feed(east_first, 250, 1, 359.95, 1).empty());
    EXPECT_EQ(feed(east_first, 300, 1, 360.0, 1), Strings{"300 trig 1/0 360.00"});

    CaptureCycle wide(settings());
    wide.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(wide, 200, 1, 359.8, 1).empty());
    EXPECT_TRUE(feed(wide, 250, 1, 0.05, 1).empty());  // 0.25 apart across north
    EXPECT_TRUE(feed(wide, 300, 1, 0.0, 1).empty());
    EXPECT_EQ(feed(wide, 350, 1, 0.0, 1), Strings{"350 trig 1/0 0.00"});
}

TEST(CaptureCycle, NeverTriggersSooner100msAfterTheStopRequest) {
    CycleSettings s = settings();
    s.stop_delay = Millis(0);
    CaptureCycle cc(s);
    EXPECT_EQ(cc.settings().stop_delay, Millis(100));
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(cc, 10, 9, 30.0, 1, 10).empty());  // stationary from 30 ms on
    EXPECT_EQ(cc.next_deadline(), at(100));
    EXPECT_TRUE(cc.on_tick(at(99)).empty());
    // The rule is already met when the delay expires: triggering begins on the tick.
    EXPECT_EQ(names(cc.on_tick(at(100))), Strings{"trig 1/0 30.00"});
}

TEST(CaptureCycle, LongerStopDelayIsHonoured) {
    CycleSettings s = settings();
    s.stop_delay = Millis(250);
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(cc, 50, 4, 30.0, 1).empty());
    EXPECT_EQ(cc.next_deadline(), at(250));
    EXPECT_EQ(names(cc.on_tick(at(250))), Strings{"trig 1/0 30.00"});
}

TEST(CaptureCycle, StopDelayExpiringUnstableLeavesOnlyTheTimeoutDeadline) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_EQ(cc.next_deadline(), at(100));
    EXPECT_TRUE(cc.on_tick(at(100)).empty());
    EXPECT_EQ(cc.next_deadline(), at(30000));
    EXPECT_TRUE(cc.on_tick(at(100)).empty());  // idempotent
}

TEST(CaptureCycle, StopTimeoutAbortsNamingTheTimeoutAndHeading) {
    CycleSettings s = settings();
    s.interval = Millis(60000);
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(feed(cc, 50, 599, 47.5, 0).empty());  // moving until 29950
    EXPECT_EQ(cc.next_deadline(), at(30000));
    const Actions a = cc.on_tick(at(30000));
    EXPECT_EQ(names(a), Strings{"abort 1"});
    EXPECT_NE(abort_reason(a).find("stop timeout"), std::string::npos) << abort_reason(a);
    EXPECT_NE(abort_reason(a).find("30000 ms"), std::string::npos) << abort_reason(a);
    EXPECT_NE(abort_reason(a).find("47.50"), std::string::npos) << abort_reason(a);
    // The schedule continues: the next cycle at its interval start.
    EXPECT_EQ(cc.next_deadline(), at(60000));
    EXPECT_EQ(names(cc.on_tick(at(60000))), Strings{"p"});
    EXPECT_EQ(cc.cycle(), 2u);
}

TEST(CaptureCycle, StopTimeoutWithoutTelemetrySaysSo) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    const Actions a = cc.on_tick(at(30000));
    // interval 10 s is already over: the next cycle starts in the same call.
    EXPECT_EQ(names(a), (Strings{"abort 1", "p"}));
    EXPECT_NE(abort_reason(a).find("no telemetry"), std::string::npos) << abort_reason(a);
    EXPECT_EQ(cc.cycle(), 2u);
}

TEST(CaptureCycle, ThreeSettleFramesGiveFourTriggersSpacedWithOnlyTheLastKept) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_EQ(feed(cc, 200, 3, 30.0, 1), Strings{"300 trig 1/0 30.00"});
    EXPECT_EQ(cc.next_deadline(), at(700));
    EXPECT_TRUE(cc.on_tick(at(699)).empty());
    EXPECT_EQ(names(cc.on_tick(at(700))), Strings{"trig 1/1 30.00"});
    cc.on_telemetry(tel(30.05, 1), at(800));  // each trigger carries the latest heading
    EXPECT_EQ(tick_through(cc, 1500),
              (Strings{"1100 trig 1/2 30.05", "1500 keep 1/3 30.05", "1500 fin 1"}));
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Waiting);
}

TEST(CaptureCycle, ZeroSettleFramesGiveOneKeptTrigger) {
    CycleSettings s = settings();
    s.settle_frames = 0;
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_EQ(feed(cc, 200, 3, 30.0, 1), (Strings{"300 keep 1/0 30.00", "300 fin 1"}));
    EXPECT_EQ(cc.next_deadline(), at(10000));
}

TEST(CaptureCycle, ZeroTriggerSpacingFiresTheWholeSequenceInOneCall) {
    CycleSettings s = settings();
    s.trigger_spacing = Millis(0);
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_EQ(feed(cc, 200, 3, 30.0, 1),
              (Strings{"300 trig 1/0 30.00", "300 trig 1/1 30.00", "300 trig 1/2 30.00",
                       "300 keep 1/3 30.00", "300 fin 1"}));
}

TEST(CaptureCycle, ZeroIntervalRunsCyclesBackToBack) {
    CycleSettings s = settings();
    s.interval = Millis(0);
    s.trigger_spacing = Millis(0);
    s.settle_frames = 0;
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_EQ(feed(cc, 200, 3, 30.0, 1), (Strings{"300 keep 1/0 30.00", "300 fin 1", "300 p"}));
    EXPECT_EQ(cc.cycle(), 2u);
    EXPECT_EQ(feed(cc, 350, 4, 60.0, 1), (Strings{"450 keep 2/0 60.00", "450 fin 2", "450 p"}));
}

TEST(CaptureCycle, IntervalIsMeasuredStartToStart) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    feed(cc, 200, 3, 30.0, 1);
    EXPECT_EQ(tick_through(cc, 1500).back(), "1500 fin 1");
    EXPECT_EQ(cc.next_deadline(), at(10000));
    EXPECT_TRUE(cc.on_tick(at(9999)).empty());
    EXPECT_EQ(names(cc.on_tick(at(10000))), Strings{"p"});
}

TEST(CaptureCycle, CycleLongerThanIntervalStartsTheNextWhenItEnds) {
    CycleSettings s = settings();
    s.interval = Millis(1000);
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    feed(cc, 200, 3, 30.0, 1);
    EXPECT_EQ(tick_through(cc, 1500), (Strings{"700 trig 1/1 30.00", "1100 trig 1/2 30.00",
                                               "1500 keep 1/3 30.00", "1500 fin 1", "1500 p"}));
    EXPECT_EQ(cc.cycle(), 2u);
}

TEST(CaptureCycle, ControlChangeMidStopRestopsAtOnce) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    const Actions a = cc.set_mode(ControlMode::Point, 200.0, at(50));
    EXPECT_EQ(names(a), (Strings{"abort 1", "kd200.00"}));
    EXPECT_NE(abort_reason(a).find("point 200.00"), std::string::npos) << abort_reason(a);
    EXPECT_EQ(cc.cycle(), 2u);
    EXPECT_EQ(cc.mode(), ControlMode::Point);
    // Samples before the new stop request do not count; the new cycle's own do.
    EXPECT_EQ(feed(cc, 100, 4, 200.0, 1), Strings{"200 trig 2/0 200.00"});
}

TEST(CaptureCycle, ControlChangeMidTriggerCompletesTheSequenceThenStartsAtOnce) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    feed(cc, 200, 3, 30.0, 1);
    EXPECT_TRUE(cc.set_mode(ControlMode::Point, 200.0, at(500)).empty());
    EXPECT_EQ(tick_through(cc, 1500),
              (Strings{"700 trig 1/1 30.00", "1100 trig 1/2 30.00", "1500 keep 1/3 30.00",
                       "1500 fin 1", "1500 kd200.00"}));
    EXPECT_EQ(cc.cycle(), 2u);
}

TEST(CaptureCycle, ControlChangeWhileWaitingStartsAtOnceAndRestartsTheInterval) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    feed(cc, 200, 3, 30.0, 1);
    tick_through(cc, 1500);
    EXPECT_EQ(names(cc.set_mode(ControlMode::Point, 90.0, at(3000))), Strings{"kd90.00"});
    feed(cc, 3050, 3, 90.0, 1);
    EXPECT_EQ(tick_through(cc, 4350).back(), "4350 fin 2");
    EXPECT_EQ(cc.next_deadline(), at(13000));
    EXPECT_EQ(names(cc.set_mode(ControlMode::Sweep, std::nullopt, at(5000))), Strings{"p"});
}

TEST(CaptureCycle, UnchangedControlChangesNothing) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    EXPECT_TRUE(cc.set_mode(ControlMode::Sweep, std::nullopt, at(50)).empty());
    // A TargetHDG while sweeping is remembered for later, not acted on.
    EXPECT_TRUE(cc.set_mode(ControlMode::Sweep, 45.0, at(60)).empty());
    EXPECT_EQ(cc.cycle(), 1u);
    EXPECT_EQ(cc.target(), 45.0);
    EXPECT_EQ(names(cc.set_mode(ControlMode::Point, std::nullopt, at(70))),
              (Strings{"abort 1", "kd45.00"}));
    EXPECT_TRUE(cc.set_mode(ControlMode::Point, 45.0, at(80)).empty());
    EXPECT_EQ(cc.cycle(), 2u);
}

TEST(CaptureCycle, PauseLetsTheTriggerSequenceFinishThenStartsNothing) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    feed(cc, 200, 3, 30.0, 1);
    EXPECT_TRUE(cc.set_mode(ControlMode::Pause, std::nullopt, at(400)).empty());
    EXPECT_EQ(tick_through(cc, 1500).back(), "1500 fin 1");
    EXPECT_FALSE(cc.next_deadline().has_value());
    // Ten minutes of telemetry and ticks while paused: nothing happens.
    EXPECT_TRUE(feed(cc, 1550, 12000, 30.0, 1).empty());
    EXPECT_TRUE(cc.on_tick(at(700000)).empty());
    EXPECT_EQ(cc.cycle(), 1u);
    EXPECT_EQ(names(cc.set_mode(ControlMode::Sweep, std::nullopt, at(700001))), Strings{"p"});
}

TEST(CaptureCycle, PauseMidStopAbortsTheCycle) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    const Actions a = cc.set_mode(ControlMode::Pause, std::nullopt, at(50));
    EXPECT_EQ(names(a), Strings{"abort 1"});
    EXPECT_NE(abort_reason(a).find("pause"), std::string::npos) << abort_reason(a);
    EXPECT_FALSE(cc.next_deadline().has_value());
    EXPECT_TRUE(feed(cc, 100, 10, 30.0, 1).empty());
}

TEST(CaptureCycle, StartingPausedRunsNoCycle) {
    CaptureCycle cc(settings());
    EXPECT_TRUE(cc.start(ControlMode::Pause, std::nullopt, at(0)).empty());
    EXPECT_FALSE(cc.next_deadline().has_value());
    EXPECT_TRUE(feed(cc, 50, 100, 30.0, 1).empty());
    EXPECT_EQ(cc.cycle(), 0u);
}

TEST(CaptureCycle, TargetChangeInPointMode) {
    CaptureCycle cc(settings());
    EXPECT_EQ(names(cc.start(ControlMode::Point, 100.0, at(0))), Strings{"kd100.00"});
    feed(cc, 200, 3, 100.0, 1);
    tick_through(cc, 1500);
    // While waiting: at once.
    EXPECT_EQ(names(cc.set_mode(ControlMode::Point, 250.0, at(2000))), Strings{"kd250.00"});
    // Mid-stop: re-stop at once towards the new target.
    EXPECT_EQ(names(cc.set_mode(ControlMode::Point, 300.0, at(2050))),
              (Strings{"abort 2", "kd300.00"}));
    EXPECT_EQ(cc.target(), 300.0);
    EXPECT_EQ(cc.cycle(), 3u);
}

TEST(CaptureCycle, CycleNumbersCountAbortedCycles) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    cc.set_mode(ControlMode::Point, 10.0, at(10));
    cc.set_mode(ControlMode::Point, 20.0, at(20));
    EXPECT_EQ(cc.cycle(), 3u);
    EXPECT_EQ(feed(cc, 30, 3, 20.0, 1, 50), Strings{"130 trig 3/0 20.00"});
}

TEST(CaptureCycle, CaptureNowStartsAtOnceOrRightAfterTheRunningCycle) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    feed(cc, 200, 3, 30.0, 1);
    EXPECT_TRUE(cc.capture_now(at(400)).empty());  // mid-trigger: remembered
    EXPECT_EQ(tick_through(cc, 1500), (Strings{"700 trig 1/1 30.00", "1100 trig 1/2 30.00",
                                               "1500 keep 1/3 30.00", "1500 fin 1", "1500 p"}));
    feed(cc, 1550, 3, 60.0, 1);
    tick_through(cc, 3000);
    EXPECT_EQ(cc.next_deadline(), at(11500));
    EXPECT_EQ(names(cc.capture_now(at(5000))), Strings{"p"});  // waiting: at once
    EXPECT_EQ(cc.cycle(), 3u);
}

TEST(CaptureCycle, CaptureNowWhilePausedShootsWithoutMoving) {
    CycleSettings s = settings();
    s.trigger_spacing = Millis(0);
    CaptureCycle cc(s);
    cc.start(ControlMode::Pause, std::nullopt, at(0));
    EXPECT_TRUE(cc.capture_now(at(1000)).empty());  // no motor command
    EXPECT_EQ(cc.cycle(), 1u);
    EXPECT_EQ(feed(cc, 1050, 3, 5.0, 1).back(), "1150 fin 1");
    EXPECT_FALSE(cc.next_deadline().has_value());
}

TEST(CaptureCycle, RejectsSettingsOutsideTheirRange) {
    auto rejects = [](auto edit, const std::string& name) {
        CycleSettings s = settings();
        edit(s);
        try {
            CaptureCycle cc(s);
            ADD_FAILURE() << "accepted a bad " << name;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    };
    rejects([](CycleSettings& s) { s.interval = Millis(-1); }, "interval");
    rejects([](CycleSettings& s) { s.settle_frames = -1; }, "settle_frames");
    rejects([](CycleSettings& s) { s.trigger_spacing = Millis(-5); }, "trigger_spacing");
    rejects([](CycleSettings& s) { s.stationary_is_moving = 2; }, "stationary_is_moving");
    rejects([](CycleSettings& s) { s.heading_tolerance_deg = NAN; }, "heading_tolerance_deg");
    rejects([](CycleSettings& s) { s.stable_samples = 0; }, "stable_samples");
    rejects([](CycleSettings& s) { s.stop_timeout = Millis(100); }, "stop_timeout");
}

// ---- The app's view: one timer armed at next_deadline(), telemetry at 20 Hz ----

// A gimbal that moves for move_ms after each command (p advances 30 degrees) and
// reports moving meanwhile, and inside [wobble_from, wobble_to) regardless.
struct FakeGimbal {
    int still = 1;
    Millis move{300};
    double from = 0.0;
    double to = 0.0;
    TimePoint move_start{};
    TimePoint move_end{};
    TimePoint wobble_from = at(-1);
    TimePoint wobble_to = at(-1);

    void command(const MotorCommand& c, TimePoint now) {
        from = heading(now);
        to = std::holds_alternative<cmd::DriveTo>(c) ? std::get<cmd::DriveTo>(c).heading_deg
                                                     : std::fmod(from + 30.0, 360.0);
        move_start = now;
        move_end = now + move;
    }
    double heading(TimePoint now) const {
        if (now >= move_end) return to;
        const double f = static_cast<double>((now - move_start).count()) /
                         static_cast<double>((move_end - move_start).count());
        double d = std::fmod(to - from + 540.0, 360.0) - 180.0;
        return std::fmod(from + f * d + 360.0, 360.0);
    }
    MotorTelemetry sample(TimePoint now) const {
        const bool moving = now < move_end || (now >= wobble_from && now < wobble_to);
        return tel(heading(now), moving ? 1 - still : still);
    }
};

struct Scripted {
    long ms;
    std::function<Actions(CaptureCycle&, TimePoint)> call;
};

class Tower {
  public:
    Tower(CycleSettings s, FakeGimbal g) : cc(s), gimbal(g) {}

    // The app's way: sleep until the next telemetry, script step or deadline.
    void run_event_driven(long end_ms, const std::vector<Scripted>& script) {
        long tel_ms = 0;
        std::size_t next = 0;
        for (;;) {
            const auto d = cc.next_deadline();
            const long script_ms = next < script.size() ? script[next].ms : end_ms + 1;
            const long soonest = std::min(tel_ms, script_ms);
            if (d && *d <= at(soonest)) {
                ASSERT_GE(*d, at(last_ms_)) << "deadline in the past";
                if (*d > at(end_ms)) return;
                const Actions a = cc.on_tick(*d);
                // Every wake-up must do something or move the deadline: no spinning.
                ASSERT_TRUE(!a.empty() || cc.next_deadline() != d) << "idle deadline " << ms_of(*d);
                record(ms_of(*d), a);
                ++ticks;
            } else if (soonest > end_ms) {
                return;
            } else if (script_ms <= tel_ms) {
                record(script_ms, script[next++].call(cc, at(script_ms)));
            } else {
                record(tel_ms, cc.on_telemetry(gimbal.sample(at(tel_ms)), at(tel_ms)));
                tel_ms += 50;
            }
        }
    }

    // The reference: poll on_tick every millisecond, same event order within one ms.
    void run_polling(long end_ms, const std::vector<Scripted>& script) {
        std::size_t next = 0;
        for (long t = 0; t <= end_ms; ++t) {
            record(t, cc.on_tick(at(t)));
            while (next < script.size() && script[next].ms == t) {
                record(t, script[next++].call(cc, at(t)));
            }
            if (t % 50 == 0) record(t, cc.on_telemetry(gimbal.sample(at(t)), at(t)));
        }
    }

    CaptureCycle cc;
    FakeGimbal gimbal;
    Strings trace;
    int ticks = 0;

  private:
    void record(long ms, const Actions& actions) {
        last_ms_ = ms;
        for (const auto& a : actions) {
            trace.push_back(std::to_string(ms) + " " + describe(a));
            if (const auto* s = std::get_if<action::SendCommand>(&a)) {
                gimbal.command(s->command, at(ms));
            }
        }
    }
    long last_ms_ = 0;
};

CycleSettings trace_settings() {
    CycleSettings s = settings();
    s.interval = Millis(2000);
    s.settle_frames = 1;
    s.trigger_spacing = Millis(100);
    s.stop_timeout = Millis(1000);
    return s;
}

Scripted call_start(long ms, ControlMode m, std::optional<double> target = std::nullopt) {
    return {ms, [m, target](CaptureCycle& c, TimePoint t) { return c.start(m, target, t); }};
}
Scripted call_mode(long ms, ControlMode m, std::optional<double> target = std::nullopt) {
    return {ms, [m, target](CaptureCycle& c, TimePoint t) { return c.set_mode(m, target, t); }};
}
Scripted call_capture(long ms) {
    return {ms, [](CaptureCycle& c, TimePoint t) { return c.capture_now(t); }};
}

TEST(CaptureCycleTimeline, DrivenOnlyByNextDeadlineGivesTheExpectedTrace) {
    Tower tower(trace_settings(), FakeGimbal{});
    tower.run_event_driven(4450, {call_start(0, ControlMode::Sweep)});
    // p at 0; the gimbal moves until 300; samples at 300, 350, 400 are still.
    EXPECT_EQ(tower.trace, (Strings{"0 p", "400 trig 1/0 30.00", "500 keep 1/1 30.00", "500 fin 1",
                                    "2000 p", "2400 trig 2/0 60.00", "2500 keep 2/1 60.00",
                                    "2500 fin 2", "4000 p", "4400 trig 3/0 90.00"}));
    // Wake-ups: stop_delay expiry, then one per trigger after the first, then each start.
    EXPECT_EQ(tower.ticks, 7);
}

TEST(CaptureCycleTimeline, TenMinutesDrivenByDeadlinesMatchOneMillisecondPolling) {
    FakeGimbal g;
    g.still = 0;                // the other polarity
    g.wobble_from = at(60000);  // a gusty minute: every stop in it times out
    g.wobble_to = at(120000);
    CycleSettings s = trace_settings();
    s.settle_frames = 3;
    s.trigger_spacing = Millis(400);
    s.stationary_is_moving = 0;
    s.interval = Millis(1000);  // shorter than a cycle: back to back
    const std::vector<Scripted> script = {
        call_start(0, ControlMode::Sweep),
        call_mode(20210, ControlMode::Point, 123.4),
        call_mode(20230, ControlMode::Point, 200.0),  // mid-stop target change
        call_capture(30000),
        call_mode(150000, ControlMode::Pause),
        call_capture(200000),
        call_mode(300000, ControlMode::Sweep),
        call_mode(400125, ControlMode::Point),
        call_mode(500000, ControlMode::Point, 10.0),
    };
    Tower events(s, g);
    events.run_event_driven(600000, script);
    Tower polled(s, g);
    polled.run_polling(600000, script);
    ASSERT_FALSE(HasFailure());
    EXPECT_EQ(events.trace, polled.trace);

    auto count = [&](const std::string& word) {
        long n = 0;
        for (const auto& line : events.trace)
            n += line.find(word) != std::string::npos;
        return n;
    };
    // The scenario really exercised every path.
    EXPECT_GT(count(" fin "), 100);
    EXPECT_GT(count(" abort "), 40);  // a minute of 1 s timeouts, plus interruptions
    EXPECT_GT(count(" kd200.00"), 0);
    EXPECT_GT(count(" kd10.00"), 0);
}

}  // namespace
}  // namespace fg

namespace fg {
namespace {

// Live reload (SIGHUP): core/capture_cycle reconfigure().
TEST(CaptureCycleReload, ANewIntervalWhileWaitingRetimesTheNextCycleFromTheLastStart) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    feed(cc, 200, 3, 30.0, 1);
    EXPECT_EQ(tick_through(cc, 1500).back(), "1500 fin 1");
    EXPECT_EQ(cc.next_deadline(), at(10000));
    CycleSettings s = settings();
    s.interval = Millis(3000);
    EXPECT_TRUE(cc.reconfigure(s, at(2000)).empty());
    EXPECT_EQ(cc.next_deadline(), at(3000));
    EXPECT_EQ(names(cc.on_tick(at(3000))), Strings{"p"});
}

TEST(CaptureCycleReload, NewSettleFramesMidCycleApplyFromTheNextCycle) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    CycleSettings s = settings();
    s.settle_frames = 0;
    cc.reconfigure(s, at(100));  // Stopping: this cycle keeps its 3 settle frames
    feed(cc, 200, 3, 30.0, 1);
    EXPECT_EQ(tick_through(cc, 9000), (Strings{"700 trig 1/1 30.00", "1100 trig 1/2 30.00",
                                               "1500 keep 1/3 30.00", "1500 fin 1"}));
    cc.on_tick(at(10000));
    EXPECT_EQ(feed(cc, 10200, 3, 30.0, 1), (Strings{"10300 keep 2/0 30.00", "10300 fin 2"}));
}

TEST(CaptureCycleReload, AChangedSweepPlanStartsAtItsFirstStop) {
    CycleSettings s = settings();
    s.plan.kind = SweepKind::Headings;
    s.plan.stops = {SweepStop{90.0, {}, {}}, SweepStop{180.0, {}, {}}};
    CaptureCycle cc(s);
    EXPECT_EQ(names(cc.start(ControlMode::Sweep, std::nullopt, at(0))), Strings{"kd90.00"});
    s.plan.stops = {SweepStop{45.0, {}, {}}};
    cc.reconfigure(s, at(50));
    EXPECT_EQ(cc.goal(), 90.0);  // the running cycle finishes where it was sent
    feed(cc, 200, 3, 90.0, 1);
    tick_through(cc, 9000);
    EXPECT_EQ(names(cc.on_tick(at(10000))), Strings{"kd45.00"});
}

TEST(CaptureCycleReload, InvalidSettingsAreRefusedAndChangeNothing) {
    CaptureCycle cc(settings());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    CycleSettings s = settings();
    s.plan.kind = SweepKind::Headings;  // no stops
    EXPECT_THROW(cc.reconfigure(s, at(10)), std::invalid_argument);
    EXPECT_EQ(cc.settings().plan.kind, SweepKind::Firmware);
}

}  // namespace
}  // namespace fg
