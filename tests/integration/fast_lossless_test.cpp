// fastjxl against the real decoder: libjxl 0.7's JxlDecoder (in-process) and djxl return
// exactly the input pixels and the stored orientation, for Mono8 and RGB8, from 1x1 to
// 5 MP, odd sizes and sizes that are not a multiple of the 256-pixel group, flat,
// gradient, noise and the simulator's scene. Bad input gets an error, not a stream.

#include <gtest/gtest.h>
#include <jxl/decode.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fastjxl/fast_lossless_encoder.hpp"
#include "fastjxl/residual_coder.hpp"
#include "io/jxl_encoder.hpp"
#include "sim/scene_renderer.hpp"
#include "tests/support/process.hpp"

namespace fg::fastjxl {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

enum class Content { Flat, Gradient, Noise, Scene };

std::vector<std::uint8_t> make_pixels(Content content, std::uint32_t w, std::uint32_t h,
                                      unsigned ch) {
    if (content == Content::Scene) {
        std::vector<std::uint8_t> px;
        render_scene(SceneParams{}, 118.0, ch == 1 ? PixelFormat::Mono8 : PixelFormat::RGB8, w, h,
                     px);
        return px;
    }
    std::vector<std::uint8_t> px(std::size_t{w} * h * ch);
    std::mt19937 rng(w * 31 + h);
    for (std::uint32_t y = 0; y < h; ++y) {
        for (std::uint32_t x = 0; x < w; ++x) {
            for (unsigned c = 0; c < ch; ++c) {
                unsigned v = 200;  // Flat: not zero, so the first residual is not zero either
                if (content == Content::Gradient) v = x * 3 + y * 5 + c * 70;
                if (content == Content::Noise) v = static_cast<unsigned>(rng());
                px[(std::size_t{y} * w + x) * ch + c] = static_cast<std::uint8_t>(v);
            }
        }
    }
    return px;
}

struct Decoded {
    std::string error;  ///< empty on success
    JxlBasicInfo info{};
    std::vector<std::uint8_t> pixels;
};

/// JxlDecoder with the orientation kept, so pixels come back in sensor order.
Decoded decode(const std::vector<std::uint8_t>& jxl, unsigned ch) {
    Decoded d;
    JxlDecoder* dec = JxlDecoderCreate(nullptr);
    JxlDecoderSubscribeEvents(dec, JXL_DEC_BASIC_INFO | JXL_DEC_FULL_IMAGE);
    JxlDecoderSetKeepOrientation(dec, JXL_TRUE);
    JxlDecoderSetInput(dec, jxl.data(), jxl.size());
    JxlDecoderCloseInput(dec);
    const JxlPixelFormat format{ch, JXL_TYPE_UINT8, JXL_NATIVE_ENDIAN, 0};
    bool have_image = false;
    while (d.error.empty()) {
        const JxlDecoderStatus s = JxlDecoderProcessInput(dec);
        if (s == JXL_DEC_BASIC_INFO) {
            JxlDecoderGetBasicInfo(dec, &d.info);
        } else if (s == JXL_DEC_NEED_IMAGE_OUT_BUFFER) {
            std::size_t n = 0;
            JxlDecoderImageOutBufferSize(dec, &format, &n);
            d.pixels.resize(n);
            JxlDecoderSetImageOutBuffer(dec, &format, d.pixels.data(), n);
        } else if (s == JXL_DEC_FULL_IMAGE) {
            have_image = true;
        } else if (s == JXL_DEC_SUCCESS) {
            break;
        } else {
            d.error = "JxlDecoderProcessInput returned " + std::to_string(s);
        }
    }
    if (d.error.empty() && !have_image) d.error = "no image decoded";
    JxlDecoderDestroy(dec);
    return d;
}

std::vector<std::uint8_t> encode_ok(const std::vector<std::uint8_t>& px, std::uint32_t w,
                                    std::uint32_t h, unsigned ch, unsigned orientation,
                                    unsigned threads = 1) {
    FastLosslessEncoder encoder;
    std::vector<std::uint8_t> out;
    const std::string err =
        encoder.encode({px.data(), w, h, ch, orientation}, px.size(), {threads}, out);
    EXPECT_EQ(err, "");
    return out;
}

struct Case {
    std::uint32_t width;
    std::uint32_t height;
    unsigned channels;
    Content content;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    static const char* kContent[] = {"Flat", "Gradient", "Noise", "Scene"};
    const Case& c = info.param;
    return std::string(c.channels == 1 ? "Mono8_" : "RGB8_") + std::to_string(c.width) + "x" +
           std::to_string(c.height) + "_" + kContent[static_cast<int>(c.content)];
}

class DecodesToTheInputPixels : public ::testing::TestWithParam<Case> {};

TEST_P(DecodesToTheInputPixels, WithTheStoredOrientation) {
    const Case& c = GetParam();
    const auto px = make_pixels(c.content, c.width, c.height, c.channels);
    const auto jxl = encode_ok(px, c.width, c.height, c.channels, 8);
    const Decoded d = decode(jxl, c.channels);
    ASSERT_EQ(d.error, "");
    EXPECT_EQ(d.info.xsize, c.width);
    EXPECT_EQ(d.info.ysize, c.height);
    EXPECT_EQ(d.info.num_color_channels, c.channels);
    EXPECT_EQ(d.info.bits_per_sample, 8u);
    EXPECT_EQ(d.info.orientation, JXL_ORIENT_ROTATE_90_CCW);
    ASSERT_EQ(d.pixels.size(), px.size());
    EXPECT_TRUE(d.pixels == px) << "decoded pixels differ from the input";
}

INSTANTIATE_TEST_SUITE_P(
    FastLossless, DecodesToTheInputPixels,
    ::testing::Values(Case{1, 1, 1, Content::Flat}, Case{1, 1, 3, Content::Noise},
                      Case{2, 1, 1, Content::Gradient}, Case{1, 7, 3, Content::Gradient},
                      Case{7, 5, 1, Content::Noise}, Case{256, 256, 1, Content::Scene},
                      Case{256, 256, 3, Content::Noise}, Case{257, 255, 3, Content::Gradient},
                      Case{255, 257, 1, Content::Noise}, Case{513, 3, 1, Content::Gradient},
                      Case{3, 600, 3, Content::Flat}, Case{1001, 777, 1, Content::Noise},
                      Case{999, 515, 3, Content::Scene}, Case{2100, 300, 3, Content::Gradient},
                      Case{300, 2100, 1, Content::Scene}, Case{2464, 2056, 1, Content::Scene},
                      Case{2464, 2056, 3, Content::Scene}, Case{2464, 2056, 1, Content::Noise},
                      Case{2464, 2056, 3, Content::Flat}),
    case_name);

TEST(FastLossless, StoresIdentityOrientationWhenNotRotated) {
    const auto px = make_pixels(Content::Gradient, 40, 30, 3);
    const Decoded d = decode(encode_ok(px, 40, 30, 3, 1), 3);
    ASSERT_EQ(d.error, "");
    EXPECT_EQ(d.info.orientation, JXL_ORIENT_IDENTITY);
    EXPECT_TRUE(d.pixels == px);
}

TEST(FastLossless, ThreadsGiveTheSameBytesAsOneThread) {
    const auto px = make_pixels(Content::Scene, 1200, 900, 3);
    const auto one = encode_ok(px, 1200, 900, 3, 8, 1);
    const auto four = encode_ok(px, 1200, 900, 3, 8, 4);
    EXPECT_TRUE(one == four);
    EXPECT_TRUE(decode(four, 3).pixels == px);
}

TEST(FastLossless, BaselinePathWithoutSimdWritesTheSameBytesAndDecodes) {
    for (unsigned ch : {1U, 3U}) {
        const auto px = make_pixels(Content::Scene, 700, 300, ch);
        allow_simd(false);
        EXPECT_FALSE(simd_in_use());
        const auto baseline = encode_ok(px, 700, 300, ch, 8);
        allow_simd(true);
        const auto simd = encode_ok(px, 700, 300, ch, 8);
        EXPECT_TRUE(baseline == simd) << ch << " channels";
        EXPECT_TRUE(decode(baseline, ch).pixels == px) << ch << " channels";
    }
}

TEST(FastLossless, OneEncoderReusedForDifferentFramesStaysCorrect) {
    FastLosslessEncoder encoder;
    std::vector<std::uint8_t> out;
    for (const Case& c : {Case{600, 400, 3, Content::Noise}, Case{1, 1, 1, Content::Flat},
                          Case{300, 500, 1, Content::Scene}}) {
        const auto px = make_pixels(c.content, c.width, c.height, c.channels);
        ASSERT_EQ(encoder.encode({px.data(), c.width, c.height, c.channels, 1}, px.size(), {}, out),
                  "");
        EXPECT_TRUE(decode(out, c.channels).pixels == px) << c.width << "x" << c.height;
    }
}

TEST(FastLossless, DjxlDecodesTheSimulatorSceneToTheSamePixels) {
    ASSERT_TRUE(fs::exists("/usr/bin/djxl")) << "libjxl-tools is not installed";
    test::TempDir dir{"fg-fastjxl-test"};
    const auto px = make_pixels(Content::Scene, 640, 480, 1);
    const auto jxl = encode_ok(px, 640, 480, 1, 1);
    {
        std::ofstream f(dir.path() / "in.jxl", std::ios::binary);
        f.write(reinterpret_cast<const char*>(jxl.data()),
                static_cast<std::streamsize>(jxl.size()));
    }
    auto proc = test::Process::spawn(
        {"/usr/bin/djxl", (dir.path() / "in.jxl").string(), (dir.path() / "out.pgm").string()},
        dir.path() / "djxl.log");
    const auto rc = proc.wait_exit(60s);
    ASSERT_TRUE(rc.has_value() && *rc == 0) << test::read_file(dir.path() / "djxl.log");
    const std::string pgm = test::read_file(dir.path() / "out.pgm");
    const std::string header = "P5\n640 480\n255\n";
    ASSERT_EQ(pgm.substr(0, header.size()), header);
    EXPECT_TRUE(pgm.compare(header.size(), std::string::npos, std::string(px.begin(), px.end())) ==
                0);
}

TEST(FastLossless, AutoChoosesTheFastEncoderOnlyForLosslessEffortOne) {
    EXPECT_EQ(resolve_jxl_encoder(JxlEncoderChoice::Auto, 0.0, 1), JxlEncoderKind::Fast);
    EXPECT_EQ(resolve_jxl_encoder(JxlEncoderChoice::Auto, 0.0, 2), JxlEncoderKind::Libjxl);
    EXPECT_EQ(resolve_jxl_encoder(JxlEncoderChoice::Auto, 1.0, 1), JxlEncoderKind::Libjxl);
    EXPECT_EQ(resolve_jxl_encoder(JxlEncoderChoice::Libjxl, 0.0, 1), JxlEncoderKind::Libjxl);
    EXPECT_EQ(resolve_jxl_encoder(JxlEncoderChoice::Fast, 0.0, 1), JxlEncoderKind::Fast);
}

TEST(FastLossless, TheDaemonsFrameEncoderWritesRotatedFramesWithTheFastEncoder) {
    Frame f;
    f.camera = "NIR";
    f.format = PixelFormat::RGB8;
    f.width = 321;
    f.height = 123;
    f.rotate = Rotation::Ccw90;
    f.pixels = make_pixels(Content::Scene, f.width, f.height, 3);
    JxlFrameEncoder encoder;
    const EncodeResult fast = encoder.encode(f, JxlSettings{0.0, 1, JxlEncoderKind::Fast});
    ASSERT_TRUE(fast.ok()) << fast.error;
    const Decoded d = decode(fast.bytes, 3);
    ASSERT_EQ(d.error, "");
    EXPECT_EQ(d.info.orientation, JXL_ORIENT_ROTATE_90_CCW);
    EXPECT_TRUE(d.pixels == f.pixels.bytes());
    const EncodeResult lib = encoder.encode(f, JxlSettings{0.0, 1, JxlEncoderKind::Libjxl});
    ASSERT_TRUE(lib.ok()) << lib.error;
    EXPECT_TRUE(decode(lib.bytes, 3).pixels == f.pixels.bytes());
    EXPECT_FALSE(fast.bytes == lib.bytes) << "both settings went to the same encoder";
    const EncodeResult lossy = encoder.encode(f, JxlSettings{1.0, 1, JxlEncoderKind::Fast});
    EXPECT_NE(lossy.error.find("lossless only"), std::string::npos) << lossy.error;
    EXPECT_TRUE(lossy.bytes.empty());
}

TEST(FastLossless, RejectsImagesItCannotEncodeWithAnErrorNamingTheProblem) {
    FastLosslessEncoder encoder;
    std::vector<std::uint8_t> out = {1, 2, 3};
    std::vector<std::uint8_t> px(12, 0);
    EXPECT_NE(encoder.encode({px.data(), 0, 4, 1, 1}, 0, {}, out).find("at least 1"),
              std::string::npos);
    EXPECT_NE(encoder.encode({px.data(), 2, 2, 2, 1}, 8, {}, out).find("channels"),
              std::string::npos);
    EXPECT_NE(encoder.encode({px.data(), 2, 2, 3, 1}, 11, {}, out).find("exactly 12"),
              std::string::npos);
    EXPECT_NE(encoder.encode({px.data(), 2, 2, 3, 9}, 12, {}, out).find("orientation"),
              std::string::npos);
    EXPECT_EQ(out, (std::vector<std::uint8_t>{1, 2, 3})) << "a rejected frame changed the output";
}

}  // namespace
}  // namespace fg::fastjxl
