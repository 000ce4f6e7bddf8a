// Back-pressure from the encoders with fake time (TimePoint{} + N ms): BacklogWait
// alone, then inside CaptureCycle, where a due cycle waits for the queues up to
// the bound and never spins on a deadline in the past.
#include "core/backlog_wait.hpp"

#include <gtest/gtest.h>

#include "core/capture_cycle.hpp"
#include "tests/support/cycle_fixtures.hpp"
#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using test::at;
using test::stationary_at;

TEST(BacklogWait, TheMarkIsOneQueuedFramePerCamera) {
    EXPECT_FALSE(backlog_over_mark({}, 100));
    EXPECT_FALSE(backlog_over_mark({{"RGB", 1}, {"NIR", 0}}, 100));
    EXPECT_TRUE(backlog_over_mark({{"RGB", 1}, {"NIR", 2}}, 100));
}

TEST(BacklogWait, AQueueOfOneFrameWaitsUntilItIsEmptySoTheNextFrameFits) {
    EXPECT_FALSE(backlog_over_mark({{"RGB", 0}}, 1));
    EXPECT_TRUE(backlog_over_mark({{"RGB", 1}}, 1));
    EXPECT_TRUE(backlog_over_mark({{"RGB", 2}}, 2));
    EXPECT_FALSE(backlog_over_mark({{"RGB", 1}}, 2));
}

TEST(BacklogWait, UnderTheMarkACycleStartsAtOnce) {
    BacklogWait w(Millis(5000));
    EXPECT_TRUE(w.may_start(at(0)));
    EXPECT_EQ(w.waits(), 0u);
    EXPECT_FALSE(w.deadline());
}

TEST(BacklogWait, OverTheMarkACycleWaitsUntilTheQueuesCatchUpAndTheTimeIsCounted) {
    BacklogWait w(Millis(5000));
    w.set_over(true, at(0));
    EXPECT_FALSE(w.may_start(at(100)));
    EXPECT_FALSE(w.may_start(at(900)));  // still the same wait
    EXPECT_EQ(w.deadline(), at(5100));
    EXPECT_EQ(w.waited(at(600)), Millis(500));
    w.set_over(false, at(1600));
    EXPECT_TRUE(w.may_start(at(1600)));
    EXPECT_EQ(w.waits(), 1u);
    EXPECT_EQ(w.waits_expired(), 0u);
    EXPECT_EQ(w.waited(at(9000)), Millis(1500));
    EXPECT_FALSE(w.deadline());
}

TEST(BacklogWait, AtTheBoundTheCycleStartsAnywayAndTheWaitCountsAsExpired) {
    BacklogWait w(Millis(5000));
    w.set_over(true, at(0));
    EXPECT_FALSE(w.may_start(at(0)));
    EXPECT_FALSE(w.may_start(at(4999)));
    EXPECT_TRUE(w.may_start(at(5000)));
    EXPECT_EQ(w.waits_expired(), 1u);
    EXPECT_EQ(w.waited(at(5000)), Millis(5000));
    EXPECT_FALSE(w.may_start(at(6000))) << "the next due cycle waits again";
    EXPECT_EQ(w.waits(), 2u);
}

TEST(BacklogWait, AZeroBoundNeverWaits) {
    BacklogWait w(Millis(0));
    w.set_over(true, at(0));
    EXPECT_TRUE(w.may_start(at(0)));
    EXPECT_EQ(w.waits(), 0u);
}

TEST(BacklogWait, OnlyADueCycleIsCountedAsWaiting) {
    BacklogWait w(Millis(5000));
    w.set_over(true, at(0));
    EXPECT_FALSE(w.may_start(at(0)));
    w.not_due(at(200));  // e.g. paused: the wait ends there
    EXPECT_EQ(w.waited(at(4000)), Millis(200));
    EXPECT_FALSE(w.deadline());
}

// Back to back cycles (interval 0), one kept trigger each, five seconds' bound.
CycleSettings back_to_back() {
    CycleSettings s = test::one_trigger_cycles();
    s.backlog_wait = Millis(5000);
    return s;
}

// Runs cycle 1 to its end at 200 ms: the stop request at 0, the encoders' backlog over
// its mark at 100 ms when `over`, a stationary sample after stop_delay.
void finish_first_cycle(CaptureCycle& cc, bool over) {
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    cc.set_encoder_backlog(over, at(100));
    cc.on_telemetry(stationary_at(30.0), at(200));
}

bool sends_a_stop(const Actions& actions) {
    for (const auto& a : actions) {
        if (std::holds_alternative<action::SendCommand>(a)) return true;
    }
    return false;
}

TEST(CaptureCycleBacklog, ADueCycleWaitsForTheEncodersAndStartsWhenAWorkerCatchesUp) {
    CaptureCycle cc(back_to_back());
    finish_first_cycle(cc, true);
    EXPECT_EQ(cc.cycle(), 1u) << "the next cycle would only make frames to drop";
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Waiting);
    EXPECT_EQ(cc.next_deadline(), at(5200)) << "the bound, not the past due start (no spin)";
    EXPECT_TRUE(cc.on_tick(at(3000)).empty());

    const Actions go = cc.set_encoder_backlog(false, at(3200));
    EXPECT_TRUE(sends_a_stop(go));
    EXPECT_EQ(cc.cycle(), 2u);
    EXPECT_EQ(cc.backlog().waits(), 1u);
    EXPECT_EQ(cc.backlog().waited(at(3200)), Millis(3000));
    EXPECT_EQ(cc.backlog().waits_expired(), 0u);
}

TEST(CaptureCycleBacklog, AtTheBoundTheCycleStartsWithTheQueuesStillFull) {
    CaptureCycle cc(back_to_back());
    finish_first_cycle(cc, true);
    const auto bound = cc.next_deadline();
    ASSERT_EQ(bound, at(5200));
    EXPECT_TRUE(sends_a_stop(cc.on_tick(*bound)));
    EXPECT_EQ(cc.cycle(), 2u);
    EXPECT_EQ(cc.backlog().waits_expired(), 1u);
}

TEST(CaptureCycleBacklog, ARunningCycleIsNeverInterruptedByTheBacklog) {
    CaptureCycle cc(back_to_back());
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    ASSERT_EQ(cc.phase(), CaptureCycle::Phase::Stopping);
    EXPECT_TRUE(cc.set_encoder_backlog(true, at(50)).empty());
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Stopping);
    cc.on_telemetry(stationary_at(30.0), at(200));
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Waiting) << "cycle 1 triggered and finished";
}

TEST(CaptureCycleBacklog, PausedNoWaitIsCounted) {
    CaptureCycle cc(back_to_back());
    cc.start(ControlMode::Pause, std::nullopt, at(0));
    cc.set_encoder_backlog(true, at(0));
    cc.on_tick(at(9000));
    EXPECT_EQ(cc.backlog().waits(), 0u);
    EXPECT_EQ(cc.next_deadline(), std::nullopt);
}

TEST(CaptureCycleBacklog, WithoutABoundTheNextCycleStartsAsBefore) {
    CycleSettings s = back_to_back();
    s.backlog_wait = Millis(0);
    CaptureCycle cc(s);
    finish_first_cycle(cc, true);
    EXPECT_EQ(cc.cycle(), 2u);
}

}  // namespace
}  // namespace fg
