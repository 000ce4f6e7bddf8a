// The rate cap of the image lane (core/rate_pacer.hpp), over a simulated minute.

#include "core/rate_pacer.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

using namespace std::chrono_literals;

TEST(RatePacer, WithoutACapEveryMessageMayGoAtOnce) {
    RatePacer p;
    const TimePoint t = TimePoint{} + 1s;
    p.sent(1'000'000, t);
    EXPECT_TRUE(p.ready(t));
}

TEST(RatePacer, OverAMinuteOfBackToBackChunksTheRateHoldsWithinOnePercent) {
    RatePacer p(32'000);  // 256 kbit/s
    TimePoint now = TimePoint{} + 10s;
    const TimePoint end = now + 60s;
    std::uint64_t bytes = 0;
    while (now < end) {
        if (!p.ready(now)) {
            now = p.next_at();  // the lane's timer fires then
            continue;
        }
        p.sent(16'500, now);  // a 16 KiB chunk and its header
        bytes += 16'500;
        now += 3ms;  // the broker's acknowledgement
    }
    const double rate = static_cast<double>(bytes) / 60.0;
    EXPECT_NEAR(rate, 32'000.0, 320.0);
}

TEST(RatePacer, AnIdleLinkEarnsNoBurst) {
    RatePacer p(1000);
    const TimePoint t0 = TimePoint{} + 1s;
    p.sent(1000, t0);
    const TimePoint later = t0 + 100s;  // idle for a long time
    ASSERT_TRUE(p.ready(later));
    p.sent(1000, later);
    EXPECT_FALSE(p.ready(later + 500ms)) << "the idle time was credited as a burst";
    EXPECT_TRUE(p.ready(later + 1s));
}

TEST(RatePacer, ANewRateAppliesFromTheNextMessage) {
    RatePacer p(1000);
    const TimePoint t0 = TimePoint{} + 1s;
    p.set_rate(0);
    p.sent(5000, t0);
    EXPECT_TRUE(p.ready(t0));
    p.set_rate(2000);
    p.sent(2000, t0);
    EXPECT_FALSE(p.ready(t0 + 999ms));
    EXPECT_TRUE(p.ready(t0 + 1s));
}

}  // namespace
}  // namespace fg
