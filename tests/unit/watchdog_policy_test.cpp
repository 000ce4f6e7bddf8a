// When the daemon may ping systemd's watchdog: the loop runs (the ping is a
// loop timer) and the encoder is not wedged.
#include "core/watchdog_policy.hpp"

#include <gtest/gtest.h>

#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using std::chrono::minutes;
using test::at;

WatchdogPolicy policy(long interval_ms = 30000) {
    return WatchdogPolicy(WatchdogSettings{Millis(interval_ms), minutes(5)}, at(0));
}

TEST(WatchdogPolicy, PingsAtHalfTheWatchdogInterval) {
    EXPECT_EQ(policy(30000).ping_period(), Millis(15000));
    EXPECT_EQ(policy(1).ping_period(), Millis(1));  // never a zero period
}

TEST(WatchdogPolicy, AnIdleEncoderIsHealthyForever) {
    auto p = policy();
    for (long t = 0; t < 24 * 3600 * 1000L; t += 15000)
        EXPECT_FALSE(p.verdict(0, at(t))) << t;
}

TEST(WatchdogPolicy, FramesWaitingWhileFramesFinishAreHealthy) {
    auto p = policy();
    for (long t = 0; t < 3600 * 1000L; t += 15000) {
        p.on_encoder_progress(at(t));
        EXPECT_FALSE(p.verdict(40, at(t + 1000))) << t;
    }
}

TEST(WatchdogPolicy, FramesWaitingAndNoneFinishedForTheStallLimitWithholdThePing) {
    auto p = policy();
    EXPECT_FALSE(p.verdict(0, at(1000)));  // idle until 1 s
    EXPECT_FALSE(p.verdict(12, at(1000 + 299999)));
    const auto why = p.verdict(12, at(1000 + 300000));
    ASSERT_TRUE(why);
    EXPECT_EQ(*why, "encoder: no frame saved or failed for 300 s with 12 waiting");
}

TEST(WatchdogPolicy, TheStallClockStartsWhenFramesBeginToWaitNotAtTheLastFrame) {
    auto p = policy();
    p.on_encoder_progress(at(0));
    EXPECT_FALSE(p.verdict(0, at(3600000)));          // an hour idle, nothing waiting
    EXPECT_FALSE(p.verdict(4, at(3600000 + 15000)));  // frames arrive: not an hour's stall
    EXPECT_TRUE(p.verdict(4, at(3600000 + 300000)));
}

TEST(WatchdogPolicy, ProgressAfterAStallMakesItHealthyAgain) {
    auto p = policy();
    ASSERT_TRUE(p.verdict(3, at(300000)));
    p.on_encoder_progress(at(301000));
    EXPECT_FALSE(p.verdict(2, at(302000)));
}

}  // namespace
}  // namespace fg
