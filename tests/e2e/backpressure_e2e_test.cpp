// Black-box (issue 12 item 1): back-pressure from the encoders. The real
// `firegimbal --sim` with a deliberately slow encoder (libjxl lossless at effort 9,
// one worker) and short queues, cycles back to back, against a real mosquitto.
// With back-pressure on, due cycles wait for the queues: nothing is dropped and
// every completed cycle's frames are saved and announced. With it off
// (backlog_wait_s = 0) the same tower drops frames, so the first test proves the
// feature and not a fast machine.

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::uint64_t counter(const Json& status, const char* name) {
    return status.at("counters").at(name).get<std::uint64_t>();
}

std::size_t jxl_files(const fs::path& root) {
    std::size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(root))
        n += e.is_regular_file() && e.path().extension() == ".jxl";
    return n;
}

class BackpressureE2E : public TowerTest {
  protected:
    void SetUp() override {
        TowerTest::SetUp();
        tower_.config()
            .set("jxl", "encoder", "libjxl")
            .set("jxl", "effort", 9LL)
            .set("jxl", "workers", 1LL)
            .set("storage", "queue_depth", 2LL)
            .set("capture", "trigger_spacing_ms", 0LL)
            .cameras({"RGB", "NIR"}, 320, 240);  // about a second per frame at effort 9
    }
};

TEST_F(BackpressureE2E, WithASlowEncoderNothingIsDroppedAndEveryCyclesFramesAreSaved) {
    tower_.start();
    const auto waited = wait_status(
        probe_,
        [](const Json& s) {
            return counter(s, "cycles_completed") >= 4 && counter(s, "backlog_waits") >= 2;
        },
        120s);
    ASSERT_TRUE(waited) << "the encoder never held a cycle back\n" << tower_.log();
    ASSERT_TRUE(send_command(probe_, R"({"cmd":"pause","id":"p1"})")) << tower_.log();

    // Paused: once the encoder has caught up, every completed cycle's two frames exist.
    const auto settled = wait_status(
        probe_,
        [](const Json& s) {
            return s.at("mode") == "pause" && s.at("encoder_backlog") == 0 &&
                   counter(s, "frames_saved") == 2 * counter(s, "cycles_completed");
        },
        120s);
    ASSERT_TRUE(settled) << tower_.log();
    EXPECT_EQ(counter(*settled, "frames_dropped"), 0u) << settled->dump();
    // (The pause may abort the cycle that was stopping: it made no frames.)
    EXPECT_LE(counter(*settled, "cycles_aborted"), 1u) << settled->dump();
    EXPECT_GT(counter(*settled, "backlog_wait_ms"), 0u) << settled->dump();
    EXPECT_EQ(jxl_files(tower_.storage()), counter(*settled, "frames_saved"));
    tower_.stop();
}

TEST_F(BackpressureE2E, WithBackpressureOffTheSameTowerDropsFrames) {
    tower_.config().set("capture", "backlog_wait_s", 0LL);
    tower_.start();
    const auto dropped = wait_status(
        probe_, [](const Json& s) { return counter(s, "frames_dropped") > 0; }, 120s);
    ASSERT_TRUE(dropped) << tower_.log();
    EXPECT_EQ(counter(*dropped, "backlog_waits"), 0u) << dropped->dump();
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
