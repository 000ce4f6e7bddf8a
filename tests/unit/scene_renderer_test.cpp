#include "sim/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace fg {
namespace {

constexpr std::uint32_t kW = 320;
constexpr std::uint32_t kH = 240;

std::vector<std::uint8_t> render(const SceneParams& p, double heading,
                                 PixelFormat fmt = PixelFormat::RGB8, std::uint32_t w = kW,
                                 std::uint32_t h = kH) {
    std::vector<std::uint8_t> out;
    render_scene(p, heading, fmt, w, h, out);
    return out;
}

struct Px {
    int r, g, b;
};

Px at(const std::vector<std::uint8_t>& img, std::uint32_t x, std::uint32_t y,
      std::uint32_t w = kW) {
    std::size_t i = (static_cast<std::size_t>(y) * w + x) * 3;
    return {img[i], img[i + 1], img[i + 2]};
}

/// The sky and the far ridge are clearly blue; the near land is not.
bool is_near_land(Px p) {
    return p.b - p.r < 15;
}

/// First row from the top that is near land, or -1.
int skyline_row(const std::vector<std::uint8_t>& img, std::uint32_t x) {
    for (std::uint32_t y = 0; y < kH; ++y)
        if (is_near_land(at(img, x, y))) return static_cast<int>(y);
    return -1;
}

/// Pixels that differ between two renders, and how they differ.
struct Diff {
    int count = 0;
    std::uint32_t min_x = kW, max_x = 0;
    double mean_x = 0;
    double saturation_change = 0;  // mean of (max-min channel) in a minus in b
};

Diff diff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    Diff d;
    auto sat = [](Px p) { return std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}); };
    for (std::uint32_t y = 0; y < kH; ++y) {
        for (std::uint32_t x = 0; x < kW; ++x) {
            Px pa = at(a, x, y), pb = at(b, x, y);
            if (pa.r == pb.r && pa.g == pb.g && pa.b == pb.b) continue;
            ++d.count;
            d.min_x = std::min(d.min_x, x);
            d.max_x = std::max(d.max_x, x);
            d.mean_x += x;
            d.saturation_change += sat(pa) - sat(pb);
        }
    }
    if (d.count > 0) {
        d.mean_x /= d.count;
        d.saturation_change /= d.count;
    }
    return d;
}

/// The same scene with its smoke turned to face away from `heading`.
SceneParams without_smoke_in_view(SceneParams p, double heading) {
    p.smoke_bearing_deg = heading + 180.0;
    return p;
}

TEST(SceneRenderer, SameInputsGiveSameBytes) {
    SceneParams p;
    std::vector<std::uint8_t> second(7, 0xAB);  // wrong size and stale content
    render_scene(p, 77.7, PixelFormat::RGB8, kW, kH, second);
    EXPECT_EQ(render(p, 77.7), second);
}

TEST(SceneRenderer, SeedChangesTheLandscape) {
    SceneParams a, b;
    b.seed = 2;
    EXPECT_NE(render(a, 77.7), render(b, 77.7));
}

TEST(SceneRenderer, HeadingsThatDifferByFullTurnsRenderIdentically) {
    SceneParams p;
    const auto zero = render(p, 0.0);
    EXPECT_EQ(zero, render(p, 360.0));
    EXPECT_EQ(zero, render(p, 720.0));
    EXPECT_EQ(zero, render(p, -360.0));
}

TEST(SceneRenderer, SkylineIsPeriodicAndAboveTheHorizon) {
    for (std::uint32_t seed : {1u, 2u, 99u}) {
        EXPECT_NEAR(skyline_elevation_deg(seed, 0.0), skyline_elevation_deg(seed, 360.0), 1e-9);
        for (int i = 0; i < 3600; ++i) {
            double e = skyline_elevation_deg(seed, i / 10.0);
            ASSERT_GT(e, 0.0) << "seed " << seed << " az " << i / 10.0;
            ASSERT_LT(e, 9.0) << "seed " << seed << " az " << i / 10.0;
        }
    }
}

// A view shifted by (w-1) columns starts with the column the first one ended
// with: the texture and skyline are continuous, also across 0/360.
TEST(SceneRenderer, ShiftedViewsShareTheSeamColumn) {
    SceneParams p;
    const double shift = p.fov_deg * (kW - 1) / kW;
    for (double h : {340.0, 20.0, 123.4, 200.0}) {
        const auto a = render(p, h);
        const auto b = render(p, h + shift);
        int worst = 0;
        for (std::uint32_t y = 0; y < kH; ++y) {
            Px pa = at(a, kW - 1, y), pb = at(b, 0, y);
            worst = std::max(
                {worst, std::abs(pa.r - pb.r), std::abs(pa.g - pb.g), std::abs(pa.b - pb.b)});
        }
        EXPECT_LE(worst, 2) << "heading " << h;
    }
}

TEST(SceneRenderer, AdjacentViewsJoinAtTheSkylineWithinAPixel) {
    SceneParams p;
    for (double h : {0.0, 330.0, 45.0, 250.0}) {
        p.smoke_bearing_deg = h + 180.0;  // keep smoke off the seam
        const auto a = render(p, h);
        const auto b = render(p, h + p.fov_deg);
        int left = skyline_row(a, kW - 1), right = skyline_row(b, 0);
        ASSERT_GT(left, 0) << "no skyline in view at heading " << h;
        ASSERT_GT(right, 0) << "no skyline in view at heading " << h + p.fov_deg;
        EXPECT_LE(std::abs(left - right), 1) << "heading " << h;
    }
}

TEST(SceneRenderer, PlumeIsVisibleOnlyWhenFacingItsBearing) {
    SceneParams p;
    p.smoke_bearing_deg = 123.4;
    int seen = 0;
    for (int h = 0; h < 360; h += 10) {
        const double off = std::abs(std::remainder(h - p.smoke_bearing_deg, 360.0));
        const Diff d = diff(render(p, h), render(without_smoke_in_view(p, h), h));
        if (off > p.fov_deg / 2 + 6) {
            EXPECT_EQ(d.count, 0) << "smoke drawn at heading " << h;
        } else if (off < p.fov_deg / 2 - 6) {
            ++seen;
            EXPECT_GT(d.count, 300) << "no plume at heading " << h;
            EXPECT_LT(d.saturation_change, -5) << "plume is not greyer at heading " << h;
        }
    }
    EXPECT_GE(seen, 2);
}

TEST(SceneRenderer, PlumeAppearsAtItsBearingInTheImage) {
    SceneParams p;
    p.smoke_bearing_deg = 200.0;
    const double px = p.fov_deg / kW;
    const double heading = 190.0;  // bearing is 10° right of centre
    const Diff d = diff(render(p, heading), render(without_smoke_in_view(p, heading), heading));
    ASSERT_GT(d.count, 300);
    const double expected_x = kW / 2.0 + 10.0 / px;
    EXPECT_NEAR(d.mean_x, expected_x, 2.0 / px);  // the wind lean is under 2°
    EXPECT_GT(d.min_x, kW / 2);
}

TEST(SceneRenderer, DenseSmokeIsBrightGreyOnlyInThePlume) {
    auto bright_grey = [](const std::vector<std::uint8_t>& img) {
        int n = 0;
        for (std::size_t i = 0; i < img.size(); i += 3) {
            int r = img[i], g = img[i + 1], b = img[i + 2];
            double y = 0.299 * r + 0.587 * g + 0.114 * b;
            if (std::abs(b - r) < 12 && std::abs(g - r) < 12 && y > 165) ++n;
        }
        return n;
    };
    SceneParams p;
    for (std::uint32_t seed : {1u, 5u, 42u}) {
        p.seed = seed;
        EXPECT_GT(bright_grey(render(p, p.smoke_bearing_deg)), 50) << "seed " << seed;
        for (double off : {60.0, 180.0, 270.0})
            EXPECT_EQ(bright_grey(render(p, p.smoke_bearing_deg + off)), 0)
                << "seed " << seed << " offset " << off;
    }
}

TEST(SceneRenderer, Mono8IsOneLuminanceBytePerPixel) {
    SceneParams p;
    const auto mono = render(p, 100.0, PixelFormat::Mono8);
    const auto rgb = render(p, 100.0, PixelFormat::RGB8);
    ASSERT_EQ(mono.size(), std::size_t{kW} * kH);
    ASSERT_EQ(rgb.size(), std::size_t{kW} * kH * 3);
    int worst = 0;
    for (std::size_t i = 0; i < mono.size(); ++i) {
        double y = 0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2];
        worst = std::max(worst, static_cast<int>(std::lround(std::abs(y - mono[i]))));
    }
    EXPECT_LE(worst, 1);
}

TEST(SceneRenderer, OddSizesAndWideFovRender) {
    SceneParams p;
    p.fov_deg = 360.0;
    EXPECT_EQ(render(p, 10.0, PixelFormat::RGB8, 1, 1).size(), 3u);
    EXPECT_EQ(render(p, 10.0, PixelFormat::Mono8, 17, 3).size(), 51u);
}

TEST(SceneRenderer, BadInputIsRejectedWithTheReason) {
    SceneParams p;
    std::vector<std::uint8_t> out;
    auto message = [&](const SceneParams& q, double heading, std::uint32_t w, std::uint32_t h) {
        try {
            render_scene(q, heading, PixelFormat::RGB8, w, h, out);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(p, 0, 0, 10).find("size 0x10"), std::string::npos);
    EXPECT_NE(message(p, 0, kMaxSceneSide + 1, 10).find("allowed 1..16384"), std::string::npos);
    SceneParams narrow = p;
    narrow.fov_deg = 0;
    EXPECT_NE(message(narrow, 0, 10, 10).find("fov_deg"), std::string::npos);
    EXPECT_NE(message(p, std::nan(""), 10, 10).find("heading_deg"), std::string::npos);
    SceneParams lost = p;
    lost.smoke_bearing_deg = INFINITY;
    EXPECT_NE(message(lost, 0, 10, 10).find("smoke_bearing_deg"), std::string::npos);
}

}  // namespace
}  // namespace fg
