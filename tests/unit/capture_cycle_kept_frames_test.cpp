// CaptureCycle with fake time: the end of a cycle waits for every camera's kept frame
// (issue 9 item 6), and a motor command that cannot be sent is a failed move (item 5).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/capture_cycle.hpp"
#include "tests/support/cycle_fixtures.hpp"
#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using Strings = std::vector<std::string>;

using test::at;
using test::stationary_at;

// "p", "kd90", "keep 1", "fin 1", "fin 1 missing NIR", "abort 1: <reason>".
Strings names(const Actions& actions) {
    Strings out;
    for (const auto& a : actions) {
        if (const auto* s = std::get_if<action::SendCommand>(&a)) {
            out.push_back(encode_command(s->command));
        } else if (const auto* t = std::get_if<action::Trigger>(&a)) {
            out.push_back((t->tag.keep ? "keep " : "trig ") + std::to_string(t->tag.cycle));
        } else if (const auto* f = std::get_if<action::CycleFinished>(&a)) {
            std::string n = "fin " + std::to_string(f->cycle);
            for (const auto& m : f->missing)
                n += " missing " + m;
            out.push_back(n);
        } else if (const auto* ab = std::get_if<action::CycleAborted>(&a)) {
            out.push_back("abort " + std::to_string(ab->cycle) + ": " + ab->reason);
        }
    }
    return out;
}

// Back to back: only the wait keeps the gimbal.
CycleSettings settings() {
    CycleSettings s = test::one_trigger_cycles();
    s.kept_frame_wait = Millis(10000);
    return s;
}

// A sweep cycle started at 0 and at rest: the kept trigger of cycle 1 goes out at 200.
CaptureCycle collecting() {
    CaptureCycle cc(settings());
    EXPECT_EQ(names(cc.start(ControlMode::Sweep, std::nullopt, at(0))), Strings{"p"});
    EXPECT_TRUE(cc.on_telemetry(stationary_at(30.0), at(50)).empty());
    EXPECT_EQ(names(cc.on_telemetry(stationary_at(30.0), at(200))), Strings{"keep 1"});
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Collecting);
    return cc;
}

TEST(CaptureCycleKeptFrames, TheGimbalStaysUntilEveryCameraAnsweredTheKeptTrigger) {
    CaptureCycle cc = collecting();
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB", "NIR"}, at(200)).empty());
    EXPECT_TRUE(cc.on_tick(at(5000)).empty());  // a camera still retrying: no `p` yet
    EXPECT_TRUE(cc.on_telemetry(stationary_at(30.0), at(5050)).empty());
    EXPECT_TRUE(cc.on_kept_answered(1, "RGB", at(6000)).empty());
    EXPECT_EQ(names(cc.on_kept_answered(1, "NIR", at(7000))), (Strings{"fin 1", "p"}));
    EXPECT_EQ(cc.cycle(), 2u);
}

TEST(CaptureCycleKeptFrames, WithoutAnAnswerTheCycleMovesOnAtTheWaitNamingTheMissingCamera) {
    CaptureCycle cc = collecting();
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB", "NIR"}, at(200)).empty());
    EXPECT_TRUE(cc.on_kept_answered(1, "RGB", at(300)).empty());
    EXPECT_EQ(cc.next_deadline(), at(10200));
    EXPECT_TRUE(cc.on_tick(at(10199)).empty());
    EXPECT_EQ(names(cc.on_tick(at(10200))), (Strings{"fin 1 missing NIR", "p"}));
}

TEST(CaptureCycleKeptFrames, ACameraGoingOfflineEndsTheWaitForIt) {
    CaptureCycle cc = collecting();
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB", "NIR"}, at(200)).empty());
    EXPECT_TRUE(cc.on_kept_answered(1, "RGB", at(300)).empty());
    EXPECT_EQ(names(cc.on_camera_gone("NIR", at(400))), (Strings{"fin 1", "p"}));
}

TEST(CaptureCycleKeptFrames, AnAnswerForAnotherCycleOrCameraDoesNotEndTheWait) {
    CaptureCycle cc = collecting();
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB"}, at(200)).empty());
    EXPECT_TRUE(cc.on_kept_answered(0, "RGB", at(300)).empty());  // a late frame of cycle 0
    EXPECT_TRUE(cc.on_kept_answered(1, "ACR", at(300)).empty());  // never asked
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Collecting);
    EXPECT_EQ(names(cc.on_kept_answered(1, "RGB", at(400))), (Strings{"fin 1", "p"}));
}

TEST(CaptureCycleKeptFrames, WhenNoCameraTookTheKeptTriggerTheCycleEndsAtOnce) {
    CaptureCycle cc = collecting();
    EXPECT_EQ(names(cc.on_kept_triggered(1, {}, at(200))), (Strings{"fin 1", "p"}));
}

TEST(CaptureCycleKeptFrames, AModeChangeWhileCollectingMovesOnlyAfterTheKeptFrames) {
    CaptureCycle cc = collecting();
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB"}, at(200)).empty());
    EXPECT_TRUE(cc.set_mode(ControlMode::Point, 90.0, at(300)).empty());
    EXPECT_EQ(names(cc.on_kept_answered(1, "RGB", at(2000))), (Strings{"fin 1", "kd90"}));
}

TEST(CaptureCycleKeptFrames, AHoldWhileCollectingLetsTheFramesFinishAndStartsNoCycle) {
    CaptureCycle cc = collecting();
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB"}, at(200)).empty());
    EXPECT_TRUE(cc.set_hold(true, "fault: stall", at(300)).empty());  // no abort: taken already
    EXPECT_EQ(names(cc.on_kept_answered(1, "RGB", at(400))), Strings{"fin 1"});
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Waiting);
    EXPECT_EQ(names(cc.set_hold(false, "", at(500))), Strings{"p"});
}

TEST(CaptureCycleKeptFrames, ZeroWaitEndsTheCycleWithTheKeptTrigger) {
    CycleSettings s = settings();
    s.kept_frame_wait = Millis(0);
    CaptureCycle cc(s);
    cc.start(ControlMode::Sweep, std::nullopt, at(0));
    cc.on_telemetry(stationary_at(30.0), at(50));
    EXPECT_EQ(names(cc.on_telemetry(stationary_at(30.0), at(200))),
              (Strings{"keep 1", "fin 1", "p"}));
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB"}, at(200)).empty());  // too late: ignored
}

TEST(CaptureCycleKeptFrames, AMotorCommandNotSentAbortsTheCycleAndRetriesAfterKSendRetry) {
    CaptureCycle cc(settings());
    EXPECT_EQ(names(cc.start(ControlMode::Point, 90.0, at(0))), Strings{"kd90"});
    const Strings aborted = names(cc.on_send_failed("serial /dev/ttyACM0 closed", at(0)));
    ASSERT_EQ(aborted.size(), 1u);
    EXPECT_EQ(aborted[0], "abort 1: motor command not sent: serial /dev/ttyACM0 closed");
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Waiting);
    EXPECT_EQ(cc.next_deadline(), at(0) + CaptureCycle::kSendRetry);  // interval 0: no spin
    EXPECT_TRUE(cc.on_tick(at(999)).empty());
    EXPECT_EQ(names(cc.on_tick(at(1000))), Strings{"kd90"});
    EXPECT_EQ(cc.cycle(), 2u);
}

TEST(CaptureCycleKeptFrames, ASendFailureWhileCollectingDoesNotAbortTheCycle) {
    CaptureCycle cc = collecting();
    EXPECT_TRUE(cc.on_kept_triggered(1, {"RGB"}, at(200)).empty());
    EXPECT_TRUE(cc.on_send_failed("serial closed", at(300)).empty());
    EXPECT_EQ(cc.phase(), CaptureCycle::Phase::Collecting);
}

}  // namespace
}  // namespace fg
