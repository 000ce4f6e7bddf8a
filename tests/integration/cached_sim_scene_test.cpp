// CachedSimScene (issue 12 item 2): a view asked for again is the same bytes a fresh
// render of the real procedural scene gives, drawn once; the unique views of a settling
// gimbal are not kept; the byte bound evicts the least recently used view; and cameras
// rendering from several threads at once get their own views.
#include "io/camera/cached_sim_scene.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "app/rendered_scene.hpp"

namespace fg {
namespace {

// A scene that counts its renders and paints each view with its heading.
class CountingScene final : public SimScene {
  public:
    std::uint32_t max_side() const override { return 4096; }
    void render(double heading_deg, PixelFormat fmt, std::uint32_t w, std::uint32_t h,
                std::vector<std::uint8_t>& pixels) const override {
        ++renders;
        pixels.assign(std::size_t{w} * h * channels(fmt), static_cast<std::uint8_t>(heading_deg));
    }
    mutable std::atomic<int> renders{0};
};

constexpr std::size_t kView = 64 * 48;  // one Mono8 view's bytes

std::vector<std::uint8_t> view(const SimScene& s, double heading,
                               PixelFormat fmt = PixelFormat::Mono8) {
    std::vector<std::uint8_t> px;
    s.render(heading, fmt, 64, 48, px);
    return px;
}

TEST(CachedSimScene, ARepeatedViewIsTheSameBytesAsAFreshRenderOfTheRealScene) {
    auto real = std::make_shared<RenderedScene>(SceneParams{});
    CachedSimScene cached(real, 64 << 20);
    for (double h : {30.0, 30.0, 30.0, 123.4}) {
        std::vector<std::uint8_t> fresh;
        real->render(h, PixelFormat::RGB8, 64, 48, fresh);
        std::vector<std::uint8_t> got;
        cached.render(h, PixelFormat::RGB8, 64, 48, got);
        EXPECT_EQ(got, fresh) << h;
    }
    EXPECT_EQ(cached.stats().hits, 1u) << "kept on the second ask, served on the third";
}

TEST(CachedSimScene, AViewIsDrawnAtMostTwiceHoweverOftenItIsAskedFor) {
    auto inner = std::make_shared<CountingScene>();
    CachedSimScene cached(inner, 64 << 20);
    for (int i = 0; i < 20; ++i)
        EXPECT_EQ(view(cached, 30.0)[0], 30);
    EXPECT_EQ(inner->renders, 2);
    EXPECT_EQ(cached.stats().hits, 18u);
    EXPECT_EQ(cached.stats().views, 1u);
}

TEST(CachedSimScene, FormatAndSizeArePartOfTheView) {
    auto inner = std::make_shared<CountingScene>();
    CachedSimScene cached(inner, 64 << 20);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(view(cached, 30.0, PixelFormat::Mono8).size(), kView);
        EXPECT_EQ(view(cached, 30.0, PixelFormat::RGB8).size(), 3 * kView);
    }
    EXPECT_EQ(cached.stats().views, 2u);
}

TEST(CachedSimScene, HeadingsSeenOnceWhileSettlingAreNotKept) {
    auto inner = std::make_shared<CountingScene>();
    CachedSimScene cached(inner, 3 * kView);
    for (int i = 0; i < 2; ++i)
        view(cached, 30.0);  // the stop: kept
    for (int i = 0; i < 100; ++i)
        view(cached, 30.0 + i * 0.001);  // a wobble: each heading once
    const int before = inner->renders;
    view(cached, 30.0);
    EXPECT_EQ(inner->renders, before) << "the stop's view was pushed out";
    EXPECT_EQ(cached.stats().views, 1u);
}

TEST(CachedSimScene, TheByteBoundEvictsTheLeastRecentlyUsedView) {
    auto inner = std::make_shared<CountingScene>();
    CachedSimScene cached(inner, 2 * kView);
    for (double h : {10.0, 10.0, 20.0, 20.0})
        view(cached, h);
    view(cached, 10.0);  // 10 is now the more recent
    for (int i = 0; i < 2; ++i)
        view(cached, 30.0);  // evicts 20
    EXPECT_LE(cached.stats().bytes, 2 * kView);
    const int before = inner->renders;
    view(cached, 10.0);
    EXPECT_EQ(inner->renders, before);
    view(cached, 20.0);
    EXPECT_EQ(inner->renders, before + 1);
}

TEST(CachedSimScene, ZeroBytesKeepsNothing) {
    auto inner = std::make_shared<CountingScene>();
    CachedSimScene cached(inner, 0);
    for (int i = 0; i < 4; ++i)
        view(cached, 30.0);
    EXPECT_EQ(inner->renders, 4);
}

TEST(CachedSimScene, CamerasOnSeveralThreadsEachGetTheirView) {
    auto inner = std::make_shared<CountingScene>();
    CachedSimScene cached(inner, 8 * kView);
    std::atomic<int> wrong{0};
    std::vector<std::thread> cameras;
    for (int c = 0; c < 4; ++c) {
        cameras.emplace_back([&, c] {
            for (int i = 0; i < 200; ++i) {
                const double h = 10.0 * (1 + (c + i) % 6);
                if (view(cached, h)[0] != static_cast<std::uint8_t>(h)) ++wrong;
            }
        });
    }
    for (auto& t : cameras)
        t.join();
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(cached.stats().hits, 0u);
}

}  // namespace
}  // namespace fg
