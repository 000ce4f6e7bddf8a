// Rest reuse (docs/capture-cycle.md, Rest reuse; core/rest_watch.hpp): a cycle at the
// heading of the previous one, the gimbal provably at rest since, sends no new stop and
// triggers on the first fresh still line; every event that breaks the proof makes the
// next cycle stop the gimbal again. Fake time: TimePoint{} + N ms.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/capture_cycle.hpp"
#include "tests/support/cycle_fixtures.hpp"
#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using Strings = std::vector<std::string>;
using test::at;
using test::ms_of;

// "kd118.00", "p", "keep 2 118.00", "trig 2 118.00", "fin 2", "abort 2".
std::string describe(const CaptureAction& a) {
    char buf[64];
    if (const auto* s = std::get_if<action::SendCommand>(&a)) {
        if (const auto* d = std::get_if<cmd::DriveTo>(&s->command)) {
            std::snprintf(buf, sizeof buf, "kd%.2f", d->heading_deg);
            return buf;
        }
        return "p";
    }
    if (const auto* t = std::get_if<action::Trigger>(&a)) {
        std::snprintf(buf, sizeof buf, "%s %llu %.2f", t->tag.keep ? "keep" : "trig",
                      static_cast<unsigned long long>(t->tag.cycle), t->tag.heading_deg);
        return buf;
    }
    if (const auto* f = std::get_if<action::CycleFinished>(&a))
        return "fin " + std::to_string(f->cycle);
    if (const auto* ab = std::get_if<action::CycleAborted>(&a))
        return "abort " + std::to_string(ab->cycle);
    return "resumed";
}

Strings names(const Actions& actions) {
    Strings out;
    for (const auto& a : actions)
        out.push_back(describe(a));
    return out;
}

int drive_to_count(const Strings& s) {
    int n = 0;
    for (const auto& x : s)
        n += x.rfind("kd", 0) == 0 || x.find(" kd") != std::string::npos ? 1 : 0;
    return n;
}

// Back-to-back point cycles at 118 deg, stationary on one line after the 100 ms stop
// delay, reuse on: cycle 1 stops the gimbal (kd118, verdict on the line at 100 ms).
class RestReuse : public ::testing::Test {
  protected:
    static CycleSettings reuse_settings() {
        CycleSettings s = test::one_trigger_cycles();
        s.reuse_rest = true;
        return s;
    }

    explicit RestReuse(CycleSettings s = reuse_settings()) : cc_(s) {}

    Strings line(long ms, double hdg = 118.0, int is_moving = 1) {
        MotorTelemetry t = test::stationary_at(hdg);
        t.is_moving = is_moving;
        return names(cc_.on_telemetry(t, at(ms)));
    }

    // Cycle 1 stopped the gimbal at 118 and finished; cycle 2 waits on the rest.
    void first_cycle_at_rest() {
        ASSERT_EQ(names(cc_.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
        ASSERT_EQ(line(50), Strings{});  // inside the stop delay
        ASSERT_EQ(line(100), (Strings{"keep 1 118.00", "fin 1"}))
            << "cycle 2 starts with no stop request: the gimbal rests where cycle 1 found it";
        ASSERT_EQ(cc_.phase(), CaptureCycle::Phase::Stopping);
    }

    // Cycle 1 at rest, cycle 2 reused it on the line at 150 ms; cycle 3 waits on the rest.
    void second_cycle_reused() {
        first_cycle_at_rest();
        ASSERT_EQ(line(150), (Strings{"keep 2 118.00", "fin 2"}));
    }

    CaptureCycle cc_;
};

TEST_F(RestReuse, BackToBackCyclesAtOneHeadingSendOneStopWhileTheGimbalStaysStill) {
    Strings all = names(cc_.start(ControlMode::Point, 118.0, at(0)));
    for (long t = 50; t <= 1000; t += 50) {
        for (auto& n : line(t))
            all.push_back(n);
    }
    EXPECT_EQ(drive_to_count(all), 1);
    // The line at 100 ms ends the stop delay; every later line is one more cycle.
    EXPECT_EQ(std::count(all.begin(), all.end(), "fin 19"), 1);
    EXPECT_EQ(cc_.cycle(), 20u);
}

TEST_F(RestReuse, AReusedCycleTriggersOnTheFirstFreshStillLineWithoutWaitingForTheStopDelay) {
    first_cycle_at_rest();
    // 10 ms after cycle 2 began: a full stop could not trigger before 200 ms.
    EXPECT_EQ(line(110), (Strings{"keep 2 118.00", "fin 2"}));
}

TEST_F(RestReuse, AReusedCycleWaitsForALineReceivedAfterThePreviousKeptTrigger) {
    first_cycle_at_rest();
    EXPECT_EQ(names(cc_.on_tick(at(105))), Strings{});
    // No line since the kept trigger: the only deadline is the end of the rest for want
    // of telemetry (the last line + stop_timeout).
    ASSERT_TRUE(cc_.next_deadline());
    EXPECT_EQ(ms_of(*cc_.next_deadline()), 100 + 30000);
}

TEST_F(RestReuse, AMovingLineBreaksTheRestAndTheCycleStopsTheGimbalAgain) {
    second_cycle_reused();
    EXPECT_EQ(line(200, 118.0, 0), Strings{"kd118.00"});
    EXPECT_EQ(line(250), Strings{}) << "a full stop waits for its stop delay again";
    EXPECT_EQ(line(300), (Strings{"keep 3 118.00", "fin 3"}));
}

TEST_F(RestReuse, AHeadingChangeBeyondTheToleranceOfTheVerdictsHeadingBreaksTheRest) {
    second_cycle_reused();
    // Still, and within arrival_tolerance_deg (1) of 118, but 0.5 from the verdict's 118.
    EXPECT_EQ(line(200, 118.5), Strings{"kd118.00"});
}

TEST_F(RestReuse, ASlowDriftIsMeasuredFromTheFirstVerdictNotFromTheLastReusedCycle) {
    second_cycle_reused();
    EXPECT_EQ(line(200, 118.1), (Strings{"keep 3 118.10", "fin 3"}));
    EXPECT_EQ(line(250, 118.2), (Strings{"keep 4 118.20", "fin 4"}));
    // 0.1 from the previous line, 0.3 from the verdict's 118.
    EXPECT_EQ(line(300, 118.3), Strings{"kd118.00"});
}

TEST(RestReuseArrival, AHeadingBeyondTheArrivalToleranceOfTheCommandedOneBreaksTheRest) {
    CycleSettings s = test::one_trigger_cycles();
    s.reuse_rest = true;
    CaptureCycle cc(s);
    const auto line = [&](long ms, double hdg) {
        return names(cc.on_telemetry(test::stationary_at(hdg), at(ms)));
    };
    ASSERT_EQ(names(cc.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
    ASSERT_EQ(line(100, 118.95), (Strings{"keep 1 118.95", "fin 1"}));
    ASSERT_EQ(line(150, 118.95), (Strings{"keep 2 118.95", "fin 2"}));
    // 0.1 from the verdict's heading, but 1.05 from the commanded 118.
    EXPECT_EQ(line(200, 119.05), Strings{"kd118.00"});
}

TEST_F(RestReuse, AMotorCommandSentPastTheCycleBreaksTheRest) {
    second_cycle_reused();
    EXPECT_EQ(names(cc_.break_rest(at(160))), Strings{"kd118.00"});
    EXPECT_EQ(line(200), Strings{}) << "the still line belongs to the new stop's delay";
}

TEST_F(RestReuse, AHoldBreaksTheRestEvenWhenItEndsNoCycle) {
    CycleSettings s = reuse_settings();
    s.kept_frame_wait = Millis(1000);
    CaptureCycle cc(s);
    const auto line = [&](long ms) {
        return names(cc.on_telemetry(test::stationary_at(118.0), at(ms)));
    };
    ASSERT_EQ(names(cc.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
    ASSERT_EQ(line(100), Strings{"keep 1 118.00"});
    ASSERT_EQ(names(cc.on_kept_triggered(1, {"RGB"}, at(101))), Strings{});
    ASSERT_EQ(names(cc.on_kept_answered(1, "RGB", at(120))), Strings{"fin 1"});  // 2 reuses
    ASSERT_EQ(line(150), Strings{"keep 2 118.00"});
    ASSERT_EQ(names(cc.on_kept_triggered(2, {"RGB"}, at(151))), Strings{});
    // Held while cycle 2 collects: the hold ends no cycle, but the gimbal may be homed.
    ASSERT_EQ(names(cc.set_hold(true, "homing", at(160))), Strings{});
    ASSERT_EQ(line(200), Strings{});
    ASSERT_EQ(names(cc.on_kept_answered(2, "RGB", at(210))), Strings{"fin 2"});
    EXPECT_EQ(names(cc.set_hold(false, "", at(5000))), Strings{"kd118.00"});
}

// [motion] rest_line_max_age_ms: a reused cycle need not wait for the next line while the
// newest still one is young. Each cycle's kept frame is answered 10 ms after its trigger.
class RestReuseYoungLine : public ::testing::Test {
  protected:
    static CycleSettings young_line_settings() {
        CycleSettings s = test::one_trigger_cycles();
        s.reuse_rest = true;
        s.kept_frame_wait = Millis(1000);
        s.rest_line_max_age = Millis(100);
        return s;
    }
    RestReuseYoungLine() : cc_(young_line_settings()) {}

    Strings line(long ms, int is_moving = 1) {
        MotorTelemetry t = test::stationary_at(118.0);
        t.is_moving = is_moving;
        return names(cc_.on_telemetry(t, at(ms)));
    }
    // Cycle `n`'s kept frame (triggered at `ms`) answered 10 ms later.
    Strings answered(std::uint64_t n, long ms) {
        EXPECT_EQ(names(cc_.on_kept_triggered(n, {"RGB"}, at(ms))), Strings{});
        return names(cc_.on_kept_answered(n, "RGB", at(ms + 10)));
    }

    CaptureCycle cc_;
};

TEST_F(RestReuseYoungLine, CyclesFollowEachOtherAtOnceWhileTheNewestStillLineIsYoung) {
    ASSERT_EQ(names(cc_.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
    ASSERT_EQ(line(100), Strings{"keep 1 118.00"});
    // No line since: cycles 2 and 3 trigger on their frames' answers, not on a line.
    EXPECT_EQ(answered(1, 100), (Strings{"fin 1", "keep 2 118.00"}));
    EXPECT_EQ(answered(2, 110), (Strings{"fin 2", "keep 3 118.00"}));
    EXPECT_EQ(answered(3, 120), (Strings{"fin 3", "keep 4 118.00"}));
}

TEST_F(RestReuseYoungLine, AnOlderNewestLineMakesTheCycleWaitForTheNextOne) {
    ASSERT_EQ(names(cc_.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
    ASSERT_EQ(line(100), Strings{"keep 1 118.00"});
    EXPECT_EQ(names(cc_.on_kept_triggered(1, {"RGB"}, at(100))), Strings{});
    // Answered 101 ms after the newest line: cycle 2 waits for a line.
    EXPECT_EQ(names(cc_.on_kept_answered(1, "RGB", at(201))), Strings{"fin 1"});
    ASSERT_TRUE(cc_.next_deadline());
    EXPECT_EQ(ms_of(*cc_.next_deadline()), 100 + 30000) << "only the rest's expiry is due";
    EXPECT_EQ(line(210), Strings{"keep 2 118.00"});
}

TEST_F(RestReuseYoungLine, AMovingLineStillBreaksTheRestAndNoYoungLineRemains) {
    ASSERT_EQ(names(cc_.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
    ASSERT_EQ(line(100), Strings{"keep 1 118.00"});
    EXPECT_EQ(line(105, 0), Strings{}) << "collecting: the gimbal stays until the frame answers";
    // The rest is broken: cycle 2 stops the gimbal again, with its full stop delay.
    EXPECT_EQ(answered(1, 106), (Strings{"fin 1", "kd118.00"}));
    EXPECT_EQ(line(150), Strings{});
    EXPECT_EQ(line(220), Strings{"keep 2 118.00"});
}

TEST_F(RestReuseYoungLine, OneCallNeverChainsCyclesWhenTheFramesAnswerAtTheTriggersInstant) {
    CycleSettings s = young_line_settings();
    s.kept_frame_wait = Millis(0);  // nothing to collect: each cycle ends at its trigger
    CaptureCycle cc(s);
    ASSERT_EQ(names(cc.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
    EXPECT_EQ(names(cc.on_telemetry(test::stationary_at(118.0), at(100))),
              (Strings{"keep 1 118.00", "fin 1"}));
    EXPECT_EQ(names(cc.on_tick(at(101))), (Strings{"keep 2 118.00", "fin 2"}));
}

TEST(RestReuseGap, ATelemetryGapAsLongAsTheStopTimeoutBreaksTheRestEvenWhenLinesResume) {
    CycleSettings s = test::one_trigger_cycles();
    s.reuse_rest = true;
    s.interval = Millis(60000);
    CaptureCycle cc(s);
    const auto line = [&](long ms) {
        return names(cc.on_telemetry(test::stationary_at(118.0), at(ms)));
    };
    ASSERT_EQ(names(cc.start(ControlMode::Point, 118.0, at(0))), Strings{"kd118.00"});
    ASSERT_EQ(line(100), (Strings{"keep 1 118.00", "fin 1"}));
    ASSERT_EQ(line(150), Strings{});
    // Silent from 150 ms to 30150 ms and more; still lines again before cycle 2 is due.
    ASSERT_EQ(line(40000), Strings{});
    ASSERT_EQ(line(59990), Strings{});
    EXPECT_EQ(names(cc.on_tick(at(60000))), Strings{"kd118.00"});
}

TEST_F(RestReuse, SilenceWhileACycleWaitsOnTheRestSendsTheStopAtTheStopTimeout) {
    first_cycle_at_rest();
    EXPECT_EQ(names(cc_.on_tick(at(30099))), Strings{});
    EXPECT_EQ(names(cc_.on_tick(at(30100))), Strings{"kd118.00"});
    // The full stop has its own stop timeout from now, not from cycle 2's start.
    ASSERT_TRUE(cc_.next_deadline());
    EXPECT_EQ(ms_of(*cc_.next_deadline()), 30100 + 100);
}

TEST_F(RestReuse, AReloadBreaksTheRest) {
    second_cycle_reused();
    EXPECT_EQ(names(cc_.reconfigure(reuse_settings(), at(160))), Strings{});
    // Cycle 3 is running: the settings apply from cycle 4, and then the rest is gone.
    EXPECT_EQ(line(200), (Strings{"keep 3 118.00", "fin 3", "kd118.00"}));
}

TEST_F(RestReuse, ANewTargetStopsTheGimbalAtItAndThenReusesTheRestThere) {
    second_cycle_reused();
    const Strings a = names(cc_.set_mode(ControlMode::Point, 200.0, at(160)));
    EXPECT_EQ(a, (Strings{"abort 3", "kd200.00"}));
    EXPECT_EQ(line(300, 200.0), (Strings{"keep 4 200.00", "fin 4"}));
    EXPECT_EQ(line(350, 200.0), (Strings{"keep 5 200.00", "fin 5"}));
    // Back at 118: the old rest is long gone.
    EXPECT_EQ(names(cc_.set_mode(ControlMode::Point, 118.0, at(360))),
              (Strings{"abort 6", "kd118.00"}));
}

TEST_F(RestReuse, AnAbortedCycleBreaksTheRest) {
    second_cycle_reused();
    EXPECT_EQ(names(cc_.set_mode(ControlMode::Pause, std::nullopt, at(160))), Strings{"abort 3"});
    EXPECT_EQ(line(200), Strings{});
    EXPECT_EQ(names(cc_.set_mode(ControlMode::Point, 118.0, at(210))), Strings{"kd118.00"});
}

TEST_F(RestReuse, ASendFailureAbortsNoCycleThatReusesTheRestAndSentNothing) {
    second_cycle_reused();
    EXPECT_EQ(names(cc_.on_send_failed("serial /dev/ttyACM0 closed", at(160))), Strings{});
    EXPECT_EQ(line(200), (Strings{"keep 3 118.00", "fin 3"}));
}

TEST(RestReuseOff, WithReuseRestOffEveryCycleStopsTheGimbalAsDesign24Says) {
    CaptureCycle cc(test::one_trigger_cycles());  // reuse_rest = false
    Strings all = names(cc.start(ControlMode::Point, 118.0, at(0)));
    for (long t = 50; t <= 1000; t += 50) {
        for (auto& n : names(cc.on_telemetry(test::stationary_at(118.0), at(t))))
            all.push_back(n);
    }
    // One stop per cycle, each cycle the 100 ms stop delay: at 0, 100, ..., 1000 ms.
    EXPECT_EQ(drive_to_count(all), 11);
}

TEST(RestReuseSweep, AHeadingsStopWithSeveralCapturesStopsOnceAndAFirmwareSweepAlways) {
    CycleSettings s = test::one_trigger_cycles();
    s.reuse_rest = true;
    s.plan.kind = SweepKind::Headings;
    s.plan.stops = {SweepStop{10.0, std::nullopt, 3}, SweepStop{100.0, std::nullopt, 1}};
    CaptureCycle cc(s);
    Strings all = names(cc.start(ControlMode::Sweep, std::nullopt, at(0)));
    for (long t = 50; t <= 300; t += 50) {
        for (auto& n : names(cc.on_telemetry(test::stationary_at(10.0), at(t))))
            all.push_back(n);
    }
    EXPECT_EQ(all, (Strings{"kd10.00", "keep 1 10.00", "fin 1", "keep 2 10.00", "fin 2",
                            "keep 3 10.00", "fin 3", "kd100.00"}));

    CycleSettings f = test::one_trigger_cycles();
    f.reuse_rest = true;
    CaptureCycle fw(f);
    Strings p = names(fw.start(ControlMode::Sweep, std::nullopt, at(0)));
    for (long t = 50; t <= 400; t += 50) {
        for (auto& n : names(fw.on_telemetry(test::stationary_at(30.0), at(t))))
            p.push_back(n);
    }
    // At 0, 100, ..., 400 ms: after `p` the controller chooses where it stops.
    EXPECT_EQ(std::count(p.begin(), p.end(), "p"), 5);
}

// next_deadline() stays exact with reuse: a run woken only at it gives the trace of a
// run ticked every millisecond (lines every 50 ms, then 31 s of silence).
TEST(RestReuseTimeline, DrivenOnlyByNextDeadlineGivesTheTraceOfEveryMillisecond) {
    const auto run = [](bool every_ms) {
        CycleSettings s = test::one_trigger_cycles();
        s.reuse_rest = true;
        CaptureCycle cc(s);
        Strings trace;
        const auto note = [&](long ms, const Actions& a) {
            for (auto& n : names(a))
                trace.push_back(std::to_string(ms) + " " + n);
        };
        note(0, cc.start(ControlMode::Point, 118.0, at(0)));
        for (long t = 1; t <= 32000; ++t) {
            const auto d = cc.next_deadline();
            if (every_ms || (d && *d <= at(t))) note(t, cc.on_tick(at(t)));
            if (t <= 500 && t % 50 == 0)
                note(t, cc.on_telemetry(test::stationary_at(118.0), at(t)));
        }
        return trace;
    };
    const Strings ticked = run(true);
    EXPECT_EQ(run(false), ticked);
    EXPECT_EQ(drive_to_count(ticked), 2) << "the first stop, and the one after the silence";
}

}  // namespace
}  // namespace fg
