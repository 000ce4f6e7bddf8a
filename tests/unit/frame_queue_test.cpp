// FrameQueue: per-camera bound with drop-oldest, round-robin service, clear on shutdown.

#include "core/frame_queue.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace fg {
namespace {

Frame make_frame(const std::string& camera, UnixMs unix_ms) {
    Frame f;
    f.camera = camera;
    f.tag.unix_ms = unix_ms;
    return f;
}

/// "A1" for camera A, unix_ms 1: the order frames come out in, compactly.
std::string label(const Frame& f) {
    return f.camera + std::to_string(f.tag.unix_ms);
}

std::vector<std::string> drain(FrameQueue& q) {
    std::vector<std::string> out;
    while (auto f = q.pop_next()) {
        out.push_back(label(*f));
        q.finished(f->camera);  // as one worker saving each frame before taking the next
    }
    return out;
}

TEST(FrameQueue, RejectsZeroDepth) {
    EXPECT_THROW(FrameQueue(0), std::invalid_argument);
}

TEST(FrameQueue, EmptyQueuePopsNothing) {
    FrameQueue q(3);
    EXPECT_TRUE(q.empty());
    EXPECT_FALSE(q.pop_next().has_value());
}

TEST(FrameQueue, OneCameraIsFifo) {
    FrameQueue q(5);
    for (int i = 1; i <= 3; ++i)
        EXPECT_FALSE(q.push(make_frame("RGB", i)).has_value());
    EXPECT_EQ(q.size(), 3u);
    EXPECT_EQ(drain(q), (std::vector<std::string>{"RGB1", "RGB2", "RGB3"}));
    EXPECT_TRUE(q.empty());
}

TEST(FrameQueue, FullQueueDropsItsOldestFrameAndCountsIt) {
    FrameQueue q(2);
    q.push(make_frame("RGB", 1));
    q.push(make_frame("RGB", 2));
    auto dropped = q.push(make_frame("RGB", 3));
    ASSERT_TRUE(dropped.has_value());
    EXPECT_EQ(label(*dropped), "RGB1");
    EXPECT_EQ(q.dropped(), 1u);
    EXPECT_EQ(q.size(), 2u);
    EXPECT_EQ(drain(q), (std::vector<std::string>{"RGB2", "RGB3"}));
}

TEST(FrameQueue, OverflowOfOneCameraDoesNotTouchAnother) {
    FrameQueue q(2);
    q.push(make_frame("NIR", 7));
    for (int i = 1; i <= 5; ++i)
        q.push(make_frame("RGB", i));
    EXPECT_EQ(q.dropped(), 3u);
    auto depths = q.depths();
    EXPECT_EQ(depths["NIR"], 1u);
    EXPECT_EQ(depths["RGB"], 2u);
    auto order = drain(q);
    EXPECT_NE(std::find(order.begin(), order.end(), "NIR7"), order.end());
}

TEST(FrameQueue, ServesCamerasRoundRobin) {
    FrameQueue q(10);
    for (int i = 1; i <= 4; ++i)
        q.push(make_frame("ACR", i));
    q.push(make_frame("NIR", 1));
    q.push(make_frame("RGB", 1));
    q.push(make_frame("RGB", 2));
    EXPECT_EQ(drain(q),
              (std::vector<std::string>{"ACR1", "NIR1", "RGB1", "ACR2", "RGB2", "ACR3", "ACR4"}));
}

TEST(FrameQueue, TurnContinuesAfterTheCameraServedLast) {
    FrameQueue q(10);
    q.push(make_frame("ACR", 1));
    ASSERT_EQ(label(*q.pop_next()), "ACR1");
    q.finished("ACR");
    // ACR was served last, so a busy ACR waits for NIR and RGB even though it queued first.
    q.push(make_frame("ACR", 2));
    q.push(make_frame("ACR", 3));
    q.push(make_frame("RGB", 1));
    q.push(make_frame("NIR", 1));
    EXPECT_EQ(drain(q), (std::vector<std::string>{"NIR1", "RGB1", "ACR2", "ACR3"}));
}

// Two workers never hold two frames of one camera: its files are saved, and announced,
// in the order of their names (the start-up reconcile relies on it).
TEST(FrameQueue, ACamerasNextFrameWaitsUntilItsFrameInProgressIsFinished) {
    FrameQueue q(10);
    q.push(make_frame("RGB", 1));
    q.push(make_frame("RGB", 2));
    q.push(make_frame("NIR", 1));
    ASSERT_EQ(label(*q.pop_next()), "NIR1");
    ASSERT_EQ(label(*q.pop_next()), "RGB1");
    EXPECT_FALSE(q.has_ready()) << "RGB2 must wait for RGB1, NIR has nothing queued";
    EXPECT_FALSE(q.pop_next().has_value());
    q.finished("NIR");
    EXPECT_FALSE(q.has_ready());
    q.finished("RGB");
    ASSERT_TRUE(q.has_ready());
    EXPECT_EQ(label(*q.pop_next()), "RGB2");
}

TEST(FrameQueue, ClearDiscardsEverythingWithoutCountingDrops) {
    FrameQueue q(4);
    q.push(make_frame("RGB", 1));
    q.push(make_frame("NIR", 1));
    q.push(make_frame("NIR", 2));
    EXPECT_EQ(q.clear(), 3u);
    EXPECT_TRUE(q.empty());
    EXPECT_EQ(q.dropped(), 0u);
    EXPECT_FALSE(q.pop_next().has_value());
    // Cameras stay listed with 0 so Status keeps reporting them.
    auto depths = q.depths();
    EXPECT_EQ(depths.size(), 2u);
    EXPECT_EQ(depths["RGB"], 0u);
}

TEST(FrameQueue, KeepsFramePayloadAndMovesItsMemoryWithoutACopy) {
    FrameQueue q(1);
    Frame f = make_frame("RGB", 42);
    f.pixels = std::vector<std::uint8_t>{1, 2, 3};
    f.width = 3;
    f.height = 1;
    const std::uint8_t* memory = f.pixels.data();
    q.push(std::move(f));
    auto out = q.pop_next();
    ASSERT_TRUE(out.has_value());
    EXPECT_EQ(out->pixels.bytes(), (std::vector<std::uint8_t>{1, 2, 3}));
    EXPECT_EQ(out->pixels.data(), memory) << "the same memory: moved, not copied";
    EXPECT_EQ(out->tag.unix_ms, 42);
}

}  // namespace
}  // namespace fg
