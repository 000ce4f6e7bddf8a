// JxlFrameEncoder against the real decoder: lossless Mono8/RGB8 output decoded by `djxl` is
// pixel-identical to the input after the stored 90 degree CCW rotation (or without rotation for
// Rotation::None); lossy output decodes at the rotated size; invalid input gets clear errors.

#include "io/jxl_encoder.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/djxl.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kDjxl = "/usr/bin/djxl";

using Image = test::Pnm;

/// Decodes with the real djxl binary (which applies the stored orientation).
Image djxl_decode(const fs::path& dir, const std::vector<std::uint8_t>& jxl, int channels) {
    return test::djxl_decode(jxl, dir, channels);
}

/// A non-square test pattern with no symmetry, so a wrong rotation or flip cannot pass.
Frame make_frame(PixelFormat format, std::uint32_t w, std::uint32_t h, Rotation rot) {
    Frame f;
    f.camera = "RGB";
    f.format = format;
    f.width = w;
    f.height = h;
    f.rotate = rot;
    const int ch = channels(format);
    f.pixels.resize(std::size_t{w} * h * static_cast<std::size_t>(ch));
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            for (int c = 0; c < ch; ++c) {
                const auto v = (x * 7u + y * 13u + (x * y) % 11u + static_cast<unsigned>(c) * 85u);
                f.pixels[(std::size_t{y} * w + x) * static_cast<std::size_t>(ch) +
                         static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(v & 0xFFu);
            }
        }
    }
    return f;
}

/// The image as displayed after a 90 degree counter-clockwise turn: the sensor's top row
/// becomes the left column, read bottom to top.
Image rotate_ccw90(const Frame& f) {
    const int ch = channels(f.format);
    Image img{f.height, f.width, ch, std::vector<std::uint8_t>(f.pixels.size())};
    for (std::uint32_t yd = 0; yd < img.height; ++yd) {
        for (std::uint32_t xd = 0; xd < img.width; ++xd) {
            const std::uint32_t xs = f.width - 1 - yd;
            const std::uint32_t ys = xd;
            for (int c = 0; c < ch; ++c) {
                img.pixels[(std::size_t{yd} * img.width + xd) * static_cast<std::size_t>(ch) +
                           static_cast<std::size_t>(c)] =
                    f.pixels[(std::size_t{ys} * f.width + xs) * static_cast<std::size_t>(ch) +
                             static_cast<std::size_t>(c)];
            }
        }
    }
    return img;
}

class JxlEncoderTest : public ::testing::Test {
  protected:
    void SetUp() override { ASSERT_TRUE(fs::exists(kDjxl)) << "libjxl-tools is not installed"; }
    test::TempDir dir_{"fg-jxl-test"};
    JxlFrameEncoder encoder_;
};

void expect_lossless_round_trip(JxlFrameEncoder& encoder, const fs::path& dir, const Frame& f) {
    EncodeResult r = encoder.encode(f, JxlSettings{0.0, 1});
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_GE(r.bytes.size(), 2u);
    EXPECT_EQ(r.bytes[0], 0xFF);  // bare codestream signature
    EXPECT_EQ(r.bytes[1], 0x0A);
    const Image decoded = djxl_decode(dir, r.bytes, channels(f.format));
    const Image expected = f.rotate == Rotation::Ccw90
                               ? rotate_ccw90(f)
                               : Image{f.width, f.height, channels(f.format), f.pixels.bytes()};
    ASSERT_EQ(decoded.channels, expected.channels);
    ASSERT_EQ(decoded.width, expected.width);
    ASSERT_EQ(decoded.height, expected.height);
    EXPECT_TRUE(decoded.pixels == expected.pixels) << "decoded pixels differ from the input";
}

TEST_F(JxlEncoderTest, LosslessMono8IsPixelIdenticalAfterCcw90) {
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::Mono8, 67, 41, Rotation::Ccw90));
}

TEST_F(JxlEncoderTest, LosslessRgb8IsPixelIdenticalAfterCcw90) {
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::RGB8, 53, 29, Rotation::Ccw90));
}

TEST_F(JxlEncoderTest, LosslessMono8WithoutRotationIsIdentical) {
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::Mono8, 67, 41, Rotation::None));
}

TEST_F(JxlEncoderTest, LosslessRgb8WithoutRotationIsIdentical) {
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::RGB8, 53, 29, Rotation::None));
}

TEST_F(JxlEncoderTest, OneEncoderIsReusedAcrossFramesOfDifferentKinds) {
    // JxlEncoderReset drops every setting: each frame must be configured from scratch.
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::RGB8, 40, 24, Rotation::Ccw90));
    EncodeResult lossy =
        encoder_.encode(make_frame(PixelFormat::Mono8, 64, 48, Rotation::None), {2.0, 3});
    ASSERT_TRUE(lossy.ok()) << lossy.error;
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::Mono8, 33, 65, Rotation::None));
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::Mono8, 33, 65, Rotation::Ccw90));
}

/// A smooth gradient (lossy coding keeps it close) that differs along both axes.
Frame make_smooth_frame(PixelFormat format, std::uint32_t w, std::uint32_t h) {
    Frame f = make_frame(format, w, h, Rotation::Ccw90);
    const int ch = channels(format);
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            for (int c = 0; c < ch; ++c) {
                const auto i = (std::size_t{y} * w + x) * static_cast<std::size_t>(ch) +
                               static_cast<std::size_t>(c);
                f.pixels[i] = static_cast<std::uint8_t>(x * 160 / w + y * 80 / h +
                                                        static_cast<unsigned>(c) * 5);
            }
        }
    }
    return f;
}

TEST_F(JxlEncoderTest, LossyDecodesAtTheRotatedSizeAndCloseToTheInput) {
    const Frame f = make_smooth_frame(PixelFormat::RGB8, 96, 64);
    EncodeResult r = encoder_.encode(f, JxlSettings{1.0, 3});
    ASSERT_TRUE(r.ok()) << r.error;
    const Image decoded = djxl_decode(dir_.path(), r.bytes, 3);
    ASSERT_EQ(decoded.width, 64u);
    ASSERT_EQ(decoded.height, 96u);
    const Image expected = rotate_ccw90(f);
    ASSERT_EQ(decoded.pixels.size(), expected.pixels.size());
    double abs_err = 0;
    for (std::size_t i = 0; i < expected.pixels.size(); ++i) {
        abs_err += std::abs(int{decoded.pixels[i]} - int{expected.pixels[i]});
    }
    // Close to the correctly rotated input (a clockwise turn would be off by ~80 on average).
    EXPECT_LT(abs_err / static_cast<double>(expected.pixels.size()), 3.0);
}

TEST_F(JxlEncoderTest, LossyMono8DecodesAtTheRotatedSize) {
    EncodeResult r =
        encoder_.encode(make_frame(PixelFormat::Mono8, 80, 30, Rotation::Ccw90), {1.0, 3});
    ASSERT_TRUE(r.ok()) << r.error;
    const Image decoded = djxl_decode(dir_.path(), r.bytes, 1);
    EXPECT_EQ(decoded.channels, 1);
    EXPECT_EQ(decoded.width, 30u);
    EXPECT_EQ(decoded.height, 80u);
}

TEST_F(JxlEncoderTest, ZeroSizeFrameIsRejectedBeforeLibjxl) {
    Frame f = make_frame(PixelFormat::Mono8, 8, 8, Rotation::None);
    f.width = 0;
    f.pixels.clear();
    EncodeResult r = encoder_.encode(f, {});
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.bytes.empty());
    EXPECT_NE(r.error.find("0x8"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("at least 1"), std::string::npos) << r.error;
}

TEST_F(JxlEncoderTest, PixelBufferOfWrongSizeIsRejected) {
    Frame f = make_frame(PixelFormat::RGB8, 10, 4, Rotation::None);
    f.pixels.resize(40);  // a Mono8-sized buffer in an RGB8 frame
    EncodeResult r = encoder_.encode(f, {});
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("40 pixel bytes"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("RGB8 10x4 needs exactly 120"), std::string::npos) << r.error;
}

TEST_F(JxlEncoderTest, OutOfRangeSettingsAreRejectedNamingTheRange) {
    const Frame f = make_frame(PixelFormat::Mono8, 8, 8, Rotation::None);
    EncodeResult effort = encoder_.encode(f, {0.0, 0});
    EXPECT_NE(effort.error.find("effort 0 is out of range: allowed 1 to 9"), std::string::npos)
        << effort.error;
    EncodeResult distance = encoder_.encode(f, {26.0, 1});
    EXPECT_NE(distance.error.find("distance"), std::string::npos) << distance.error;
    EXPECT_NE(distance.error.find("allowed 0 (lossless) to 25"), std::string::npos)
        << distance.error;
    EncodeResult negative = encoder_.encode(f, {-1.0, 1});
    EXPECT_FALSE(negative.ok());
}

TEST_F(JxlEncoderTest, EncoderStillWorksAfterRejectingAFrame) {
    Frame bad = make_frame(PixelFormat::Mono8, 8, 8, Rotation::None);
    bad.pixels.bytes().pop_back();
    ASSERT_FALSE(encoder_.encode(bad, {}).ok());
    expect_lossless_round_trip(encoder_, dir_.path(),
                               make_frame(PixelFormat::Mono8, 16, 9, Rotation::Ccw90));
}

TEST(DisplayedSize, SwapsWidthAndHeightOnlyForCcw90) {
    Frame f;
    f.width = 2464;
    f.height = 2056;
    f.rotate = Rotation::Ccw90;
    EXPECT_EQ(displayed_size(f).width, 2056u);
    EXPECT_EQ(displayed_size(f).height, 2464u);
    f.rotate = Rotation::None;
    EXPECT_EQ(displayed_size(f).width, 2464u);
    EXPECT_EQ(displayed_size(f).height, 2056u);
}

}  // namespace
}  // namespace fg
