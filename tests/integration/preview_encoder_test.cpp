// io/preview_encoder against the real decoder: a saved frame's preview, decoded by
// `djxl` (which applies the stored orientation), has the configured long side, the
// frame's aspect ratio as the saved file displays it, and the frame's content in the
// right place; failures are errors, never exceptions.

#include "io/preview_encoder.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/preview_message.hpp"
#include "tests/support/djxl.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

constexpr std::uint8_t kDark = 30;
constexpr std::uint8_t kBright = 220;

/// Sensor columns left of the middle dark, right of it bright: after Rotation::Ccw90 the
/// bright half is the displayed top, so a wrong rotation or a flip cannot pass.
Frame halves(PixelFormat format, std::uint32_t w, std::uint32_t h, Rotation rot) {
    Frame f;
    f.camera = "RGB";
    f.format = format;
    f.width = w;
    f.height = h;
    f.rotate = rot;
    f.tag.unix_ms = 1765572000123;
    const std::size_t ch = static_cast<std::size_t>(channels(format));
    f.pixels.resize(std::size_t{w} * h * ch);
    for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x)
            for (std::size_t c = 0; c < ch; ++c)
                f.pixels[(std::size_t{y} * w + x) * ch + c] = x < w / 2 ? kDark : kBright;
    return f;
}

/// The mean of the decoded image's first channel over rows [y0, y1).
double mean_rows(const test::Pnm& img, std::uint32_t y0, std::uint32_t y1) {
    double sum = 0;
    const auto ch = static_cast<std::size_t>(img.channels);
    for (std::uint32_t y = y0; y < y1; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x)
            sum += img.pixels[(std::size_t{y} * img.width + x) * ch];
    return sum / (double(y1 - y0) * img.width);
}

SavedFrame saved_as(const std::string& relative_path, UnixMs unix_ms) {
    SavedFrame s;
    s.camera = "RGB";
    s.unix_ms = unix_ms;
    s.relative_path = relative_path;
    return s;
}

PreviewSettings on(std::uint32_t px = 640, double distance = 2.0) {
    return PreviewSettings{true, px, distance};
}

TEST(PreviewEncoder, ARotatedRgbPreviewDecodesWithTheLongSideConfiguredAndTheFilesAspect) {
    test::TempDir dir("fg-preview");
    const Frame f = halves(PixelFormat::RGB8, 2464, 2056, Rotation::Ccw90);
    const MadePreview made = make_preview(f, on());
    ASSERT_TRUE(made.error.empty()) << made.error;
    EXPECT_EQ(made.shown, (PreviewSize{534, 640}));
    const test::Pnm img = test::djxl_decode(made.jxl, dir.path(), 3);
    EXPECT_EQ(img.width, 534u);  // displayed: portrait, as the saved file
    EXPECT_EQ(img.height, 640u);
    // The sensor's bright right half is the displayed top half.
    EXPECT_NEAR(mean_rows(img, 0, 300), kBright, 6.0);
    EXPECT_NEAR(mean_rows(img, 340, 640), kDark, 6.0);
}

TEST(PreviewEncoder, AnUnrotatedMonoPreviewKeepsTheSensorsOrientation) {
    test::TempDir dir("fg-preview");
    const Frame f = halves(PixelFormat::Mono8, 2464, 2056, Rotation::None);
    const MadePreview made = make_preview(f, on(320));
    ASSERT_TRUE(made.error.empty()) << made.error;
    const test::Pnm img = test::djxl_decode(made.jxl, dir.path(), 1);
    EXPECT_EQ(img.width, 320u);
    EXPECT_EQ(img.height, 267u);  // 2056 * 320 / 2464 = 267.01
}

TEST(PreviewEncoder, AHigherDistanceMakesASmallerPreview) {
    Frame f = halves(PixelFormat::RGB8, 1232, 1028, Rotation::Ccw90);
    for (std::size_t i = 0; i < f.pixels.size(); ++i)  // texture, so distance matters
        f.pixels[i] = static_cast<std::uint8_t>(f.pixels[i] + (i * 2654435761u >> 27));
    const MadePreview fine = make_preview(f, on(640, 1.0));
    const MadePreview coarse = make_preview(f, on(640, 6.0));
    ASSERT_TRUE(fine.error.empty() && coarse.error.empty()) << fine.error << coarse.error;
    EXPECT_LT(coarse.jxl.size(), fine.jxl.size());
}

TEST(PreviewEncoder, AFrameSmallerThanThePreviewIsSentAtItsOwnSize) {
    test::TempDir dir("fg-preview");
    const Frame f = halves(PixelFormat::Mono8, 160, 120, Rotation::Ccw90);
    const MadePreview made = make_preview(f, on());
    ASSERT_TRUE(made.error.empty()) << made.error;
    const test::Pnm img = test::djxl_decode(made.jxl, dir.path(), 1);
    EXPECT_EQ(img.width, 120u);
    EXPECT_EQ(img.height, 160u);
}

TEST(PreviewEncoder, AFrameWithMissingPixelsIsAnErrorNotACrash) {
    Frame f = halves(PixelFormat::RGB8, 640, 480, Rotation::Ccw90);
    f.pixels.resize(100);
    const MadePreview made = make_preview(f, on());
    EXPECT_TRUE(made.jxl.empty());
    EXPECT_NE(made.error.find("no complete pixels"), std::string::npos) << made.error;
}

TEST(PreviewEncoder, AttachAddsNothingWhileTheModeIsNone) {
    PreviewEncoder enc("T01", PreviewSettings{});
    SavedFrame saved = saved_as("RGB/5.jxl", 5);
    enc.attach(halves(PixelFormat::Mono8, 64, 48, Rotation::Ccw90), saved);
    EXPECT_TRUE(saved.preview.empty());
    EXPECT_TRUE(saved.preview_error.empty());
}

TEST(PreviewEncoder, AttachNamesTheSavedFileInThePayloadHeaderAndFollowsALiveChange) {
    test::TempDir dir("fg-preview");
    PreviewEncoder enc("T01", PreviewSettings{});
    enc.set(on(100));
    // The name actually used (the worker may have moved it on by a millisecond).
    SavedFrame saved = saved_as("RGB/1765572000124.jxl", 1765572000124);
    enc.attach(halves(PixelFormat::RGB8, 400, 300, Rotation::Ccw90), saved);
    ASSERT_TRUE(saved.preview_error.empty()) << saved.preview_error;
    std::string error;
    const auto parsed = parse_preview_payload(saved.preview, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->header.id, "T01/RGB/1765572000124.jxl");
    EXPECT_EQ(parsed->header.timestamp, 1765572000124);
    EXPECT_EQ(parsed->header.width, 75u);
    EXPECT_EQ(parsed->header.height, 100u);
    const std::vector<std::uint8_t> jxl(parsed->jxl.begin(), parsed->jxl.end());
    const test::Pnm img = test::djxl_decode(jxl, dir.path(), 3);
    EXPECT_EQ(img.width, 75u);
    EXPECT_EQ(img.height, 100u);
}

TEST(PreviewEncoder, AttachReportsAFailedPreviewInTheSavedFrameWithoutThrowing) {
    PreviewEncoder enc("T01", on());
    SavedFrame saved = saved_as("RGB/5.jxl", 5);
    Frame broken = halves(PixelFormat::RGB8, 64, 48, Rotation::Ccw90);
    broken.pixels.clear();
    EXPECT_NO_THROW(enc.attach(broken, saved));
    EXPECT_TRUE(saved.preview.empty());
    EXPECT_FALSE(saved.preview_error.empty());
}

}  // namespace
}  // namespace fg
