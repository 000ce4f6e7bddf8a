// PixelBuffer and PixelPool: a frame's bytes are moved, never copied, and a
// released buffer's memory is handed out again instead of new memory.

#include "core/pixel_pool.hpp"

#include <gtest/gtest.h>

#include <type_traits>

#include "core/frame.hpp"

namespace fg {
namespace {

// A copy of a frame does not compile: its pixels can only move.
static_assert(!std::is_copy_constructible_v<Frame> && !std::is_copy_assignable_v<Frame>);
static_assert(std::is_nothrow_move_constructible_v<Frame>);
static_assert(!std::is_copy_constructible_v<PixelBuffer>);

TEST(PixelPool, AReleasedBufferIsHandedOutAgainWithItsMemory) {
    auto pool = std::make_shared<PixelPool>(2);
    PixelBuffer first = pool->take(1000);
    ASSERT_EQ(first.size(), 1000u);
    const std::uint8_t* memory = first.data();
    first.release();
    EXPECT_TRUE(first.empty());
    PixelBuffer second = pool->take(1000);
    EXPECT_EQ(second.data(), memory) << "the returned buffer's memory, not new memory";
    const PixelPool::Stats s = pool->stats();
    EXPECT_EQ(s.allocated, 1u);
    EXPECT_EQ(s.reused, 1u);
}

TEST(PixelPool, ABufferComesHomeWhenTheFrameHoldingItIsDestroyed) {
    auto pool = std::make_shared<PixelPool>(2);
    {
        Frame f;
        f.pixels = pool->take(64);
        Frame moved = std::move(f);  // the queue and the encoder move frames along
        EXPECT_TRUE(f.pixels.empty());
        EXPECT_EQ(moved.pixels.size(), 64u);
        EXPECT_EQ(pool->stats().idle, 0u);
    }
    EXPECT_EQ(pool->stats().idle, 1u);
}

TEST(PixelPool, ATooSmallSpareIsNotUsedForABiggerFrame) {
    auto pool = std::make_shared<PixelPool>(2);
    pool->take(10).release();
    PixelBuffer big = pool->take(1000);
    EXPECT_EQ(big.size(), 1000u);
    EXPECT_EQ(pool->stats().allocated, 2u);
    EXPECT_EQ(pool->stats().idle, 1u) << "the small spare stays for a small frame";
}

TEST(PixelPool, KeepsAtMostMaxIdleSparesAndFreesTheRest) {
    auto pool = std::make_shared<PixelPool>(2);
    std::vector<PixelBuffer> burst;
    for (int i = 0; i < 5; ++i)
        burst.push_back(pool->take(100));
    burst.clear();  // a drained burst of queued frames
    const PixelPool::Stats s = pool->stats();
    EXPECT_EQ(s.idle, 2u);
    EXPECT_EQ(s.freed, 3u);
}

TEST(PixelPool, ABufferOutlivesItsPoolsOwner) {
    PixelBuffer survivor;
    {
        auto pool = std::make_shared<PixelPool>(1);
        survivor = pool->take(16);  // the camera (owner) goes; the frame still holds the pool
    }
    survivor[0] = 7;
    EXPECT_EQ(survivor[0], 7);
    survivor.release();  // returns to the pool it kept alive, which then goes too
    EXPECT_TRUE(survivor.empty());
}

TEST(PixelBuffer, BytesWithoutAHomeAreSimplyFreed) {
    PixelBuffer b(std::vector<std::uint8_t>{1, 2, 3});
    EXPECT_FALSE(b.has_home());
    EXPECT_EQ(b.size(), 3u);
    b = std::vector<std::uint8_t>{4};
    EXPECT_EQ(b.size(), 1u);
    EXPECT_EQ(b[0], 4);
    b.release();
    EXPECT_TRUE(b.empty());
}

TEST(PixelBuffer, AssigningAHomedBufferSendsTheOldBytesHomeFirst) {
    auto pool = std::make_shared<PixelPool>(2);
    PixelBuffer b = pool->take(8);
    b = PixelBuffer(std::vector<std::uint8_t>(4, 1));
    EXPECT_EQ(pool->stats().idle, 1u);
    EXPECT_FALSE(b.has_home());
}

}  // namespace
}  // namespace fg
