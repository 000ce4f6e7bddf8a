// Rate limits for repeating fault log lines, with fake time.
#include "core/rate_limiter.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using test::at;

TEST(RateLimiter, AllowsTheFirstThenOnePerPeriodAndCountsTheRest) {
    RateLimiter rl(Millis(1000));
    EXPECT_TRUE(rl.allow(at(0)));
    EXPECT_FALSE(rl.allow(at(1)));
    EXPECT_FALSE(rl.allow(at(999)));
    EXPECT_EQ(rl.suppressed(), 2u);
    EXPECT_TRUE(rl.allow(at(1000)));
    EXPECT_EQ(rl.take_suppressed(), 2u);
    EXPECT_EQ(rl.suppressed(), 0u);
    EXPECT_FALSE(rl.allow(at(1500)));  // the period runs from the last allowed one
    EXPECT_TRUE(rl.allow(at(2000)));
    EXPECT_EQ(rl.take_suppressed(), 1u);
}

TEST(RateLimiter, AFaultEveryMillisecondForAnHourLogsOncePerPeriod) {
    RateLimiter rl(Millis(60000));
    int allowed = 0;
    std::uint64_t swallowed = 0;
    for (long t = 0; t < 3600000; ++t) {
        if (rl.allow(at(t))) {
            ++allowed;
            swallowed += rl.take_suppressed();
        }
    }
    swallowed += rl.take_suppressed();
    EXPECT_EQ(allowed, 60);
    EXPECT_EQ(swallowed + static_cast<std::uint64_t>(allowed), 3600000u);  // none lost
}

TEST(RateLimiter, ZeroPeriodAllowsEveryOccurrence) {
    RateLimiter rl(Millis(0));
    for (int i = 0; i < 5; ++i)
        EXPECT_TRUE(rl.allow(at(7)));
    EXPECT_EQ(rl.take_suppressed(), 0u);
}

TEST(KeyedRateLimiter, KeysAreLimitedIndependently) {
    KeyedRateLimiter rl(Millis(1000), 8);
    EXPECT_TRUE(rl.allow("serial", at(0)));
    EXPECT_TRUE(rl.allow("camera RGB", at(1)));
    EXPECT_FALSE(rl.allow("serial", at(2)));
    EXPECT_FALSE(rl.allow("serial", at(3)));
    EXPECT_FALSE(rl.allow("camera RGB", at(4)));
    EXPECT_EQ(rl.take_suppressed("serial"), 2u);
    EXPECT_EQ(rl.take_suppressed("camera RGB"), 1u);
    EXPECT_TRUE(rl.allow("serial", at(1000)));
    EXPECT_EQ(rl.size(), 2u);
}

TEST(KeyedRateLimiter, AFloodOfDistinctKeysStaysBoundedAndRateLimited) {
    KeyedRateLimiter rl(Millis(1000), 4);
    int allowed = 0;
    for (int i = 0; i < 1000; ++i) {
        allowed += rl.allow("fault " + std::to_string(i), at(i % 500));  // all within 1 s
    }
    EXPECT_EQ(rl.size(), 4u);
    EXPECT_EQ(allowed, 5);  // four keys with a place, one for the shared overflow
    EXPECT_EQ(rl.take_suppressed("fault 999"), 995u);  // an overflow key reports the overflow
}

TEST(KeyedRateLimiter, AQuietKeyMakesRoomForANewOne) {
    KeyedRateLimiter rl(Millis(1000), 2);
    EXPECT_TRUE(rl.allow("a", at(0)));
    EXPECT_TRUE(rl.allow("b", at(0)));
    EXPECT_FALSE(rl.allow("b", at(10)));   // b holds a suppressed count
    EXPECT_TRUE(rl.allow("c", at(500)));   // full, nobody quiet: the overflow's first line
    EXPECT_FALSE(rl.allow("d", at(600)));  // ... and the overflow is rate-limited
    // At 1200 "a" is quiet (period over, nothing swallowed): "c" takes its place.
    EXPECT_TRUE(rl.allow("c", at(1200)));
    EXPECT_FALSE(rl.allow("c", at(1300)));
    EXPECT_EQ(rl.size(), 2u);
    EXPECT_EQ(rl.take_suppressed("c"), 1u);
    EXPECT_EQ(rl.take_suppressed("b"), 1u);  // never evicted while it had a count
    EXPECT_EQ(rl.take_suppressed("d"), 1u);  // "d" has no place: the overflow's count
}

}  // namespace
}  // namespace fg
