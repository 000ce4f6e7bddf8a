// Black-box: [delivery] max_kbps (issue 14) on the real `firegimbal --sim` against a real
// mosquitto, over a minute. Two cameras save far more than the cap lets through, so the
// image lane is never idle: the chunk bytes received per second stay within 10 % of the
// cap, and every CamEvent still arrives within one chunk's send time at that rate of its
// file being written (they never queue behind the chunks).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/image_chunk.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
using WallClock = std::chrono::system_clock;

constexpr long long kMaxKbps = 400;  // 50 000 bytes of payload a second
constexpr double kBytesPerSecond = kMaxKbps * 1000.0 / 8.0;
constexpr long long kChunkKb = 32;
// How long one chunk (and its header line) takes at the cap: the most a CamEvent may wait.
const auto kChunkTime = std::chrono::duration<double>((kChunkKb * 1024 + 200) / kBytesPerSecond);
constexpr auto kWindow = 60s;

class ImageRateCapE2E : public TowerTest {
  protected:
    ImageRateCapE2E() : TowerTest(Options{.dir_prefix = "fg-e2e-rate"}) {}
};

WallClock::time_point written_at(const std::filesystem::path& file) {
    const auto t = std::filesystem::last_write_time(file);
    return std::chrono::time_point_cast<WallClock::duration>(std::chrono::file_clock::to_sys(t));
}

TEST_F(ImageRateCapE2E, TheCapHoldsWithinTenPercentOverAMinuteAndCamEventsNeverWait) {
    tower_.config().cameras({"RGB", "NIR"}, 320, 240);
    tower_.config()
        .set("capture", "interval_s", 0.5)
        .set("delivery", "mode", "full")
        .set("delivery", "chunk_kb", kChunkKb)
        .set("delivery", "max_kbps", kMaxKbps);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const auto is_chunk = [](const Received& r) { return r.topic.starts_with(topic("Image/")); };
    ASSERT_TRUE(probe_.wait_for(is_chunk, 20s)) << tower_.log();
    // Let the backlog build, then measure a minute of arrivals.
    ASSERT_TRUE(wait_status(
        probe_, [](const Json& j) { return j.at("image_backlog").get<int>() > 20; }, 30s))
        << "the lane never had a backlog: the cameras produce too little for the test";
    const auto start = WallClock::now();
    const auto end = start + kWindow;
    // Chunks arrive several times a second: the first one after the minute ends it.
    ASSERT_TRUE(probe_.wait_for([&](const Received& r) { return r.at >= end; }, kWindow + 15s));
    std::vector<Received> msgs = probe_.messages();
    std::size_t chunk_bytes = 0, events = 0;
    double worst_wait_s = 0.0;
    for (const Received& r : msgs) {
        if (r.at < start || r.at >= end) continue;
        if (is_chunk(r)) chunk_bytes += r.payload.size();
        if (r.topic != topic("CamEvent")) continue;
        ++events;
        const auto e = json_of(r);
        ASSERT_TRUE(e);
        const auto file = tower_.storage() / e->at("file").get<std::string>();
        const std::chrono::duration<double> waited = r.at - written_at(file);
        worst_wait_s = std::max(worst_wait_s, waited.count());
    }
    const double rate =
        static_cast<double>(chunk_bytes) / std::chrono::duration<double>(kWindow).count();
    EXPECT_NEAR(rate, kBytesPerSecond, 0.10 * kBytesPerSecond)
        << chunk_bytes << " chunk bytes in " << kWindow.count() << " s";
    EXPECT_GT(events, 100u) << "too few CamEvents in the minute to judge their latency";
    EXPECT_LE(worst_wait_s, kChunkTime.count())
        << "a CamEvent waited " << worst_wait_s << " s after its file was written; one chunk "
        << "at the cap takes " << kChunkTime.count() << " s";
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
