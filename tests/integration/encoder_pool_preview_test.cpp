// EncoderPool + PreviewEncoder ([delivery] mode = preview) with real libjxl, a real
// filesystem and the real decoder: the worker makes the preview after the full file is
// complete and before it reports it, and a failed preview never fails the frame.

#include <gtest/gtest.h>

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/preview_message.hpp"
#include "io/encoder_pool.hpp"
#include "io/preview_encoder.hpp"
#include "tests/support/djxl.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

Frame gradient(std::uint32_t w, std::uint32_t h, UnixMs ms) {
    Frame f;
    f.camera = "NIR";
    f.format = PixelFormat::Mono8;
    f.width = w;
    f.height = h;
    f.tag.unix_ms = ms;
    f.tag.keep = true;
    f.pixels.resize(std::size_t{w} * h);
    for (std::size_t i = 0; i < f.pixels.size(); ++i)
        f.pixels[i] = static_cast<std::uint8_t>((i % w) * 255 / w);
    return f;
}

// What on_saved received (worker thread), waited on by the test.
struct Saved {
    std::mutex mu;
    std::condition_variable cv;
    std::vector<SavedFrame> frames;
    std::vector<bool> file_complete_at_preview;  // recorded by after_save

    bool wait(std::size_t n) {
        std::unique_lock lock(mu);
        return cv.wait_for(lock, 30s, [&] { return frames.size() >= n; });
    }
};

TEST(EncoderPoolPreview, ThePreviewIsMadeAfterTheFileIsCompleteAndReachesOnSaved) {
    test::TempDir dir("fg-pool-preview");
    PreviewEncoder preview("T01", PreviewSettings{true, 100, 2.0});
    Saved got;
    EncoderPool::Handlers h;
    h.on_saved = [&](const SavedFrame& s) {
        std::lock_guard lock(got.mu);
        got.frames.push_back(s);
        got.cv.notify_all();
    };
    h.on_failed = [](const std::string&, const std::string& e) { ADD_FAILURE() << e; };
    h.after_save = [&](const Frame& f, SavedFrame& s) {
        std::error_code ec;
        const bool complete = fs::file_size(dir.path() / s.relative_path, ec) == s.bytes && !ec;
        {
            std::lock_guard lock(got.mu);
            got.file_complete_at_preview.push_back(complete);
        }
        preview.attach(f, s);
    };
    EncoderPoolSettings settings;
    settings.root = dir.path();
    EncoderPool pool(settings, h);
    ASSERT_TRUE(pool.submit(gradient(400, 300, 1000)));
    ASSERT_TRUE(got.wait(1));
    pool.shutdown();
    const SavedFrame& s = got.frames.at(0);
    EXPECT_TRUE(got.file_complete_at_preview.at(0)) << "the preview ran before the file was saved";
    std::string error;
    const auto parsed = parse_preview_payload(s.preview, error);
    ASSERT_TRUE(parsed) << error << s.preview_error;
    EXPECT_EQ(parsed->header.id, "T01/" + s.relative_path);
    const test::Pnm img = test::djxl_decode(
        std::vector<std::uint8_t>(parsed->jxl.begin(), parsed->jxl.end()), dir.path(), 1);
    EXPECT_EQ(img.width, 75u);  // 400 x 300 turned CCW (the default rotation), long side 100
    EXPECT_EQ(img.height, 100u);
    EXPECT_EQ(pool.frames_saved(), 1u);
}

TEST(EncoderPoolPreview, AFailedPreviewLeavesTheSavedFrameAndItsReportIntact) {
    test::TempDir dir("fg-pool-preview");
    PreviewEncoder preview("T01", PreviewSettings{true, 100, 2.0});
    Saved got;
    EncoderPool::Handlers h;
    h.on_saved = [&](const SavedFrame& s) {
        std::lock_guard lock(got.mu);
        got.frames.push_back(s);
        got.cv.notify_all();
    };
    h.on_failed = [](const std::string&, const std::string& e) { ADD_FAILURE() << e; };
    // The frame the preview sees has lost its pixels: the preview fails, the file does not.
    h.after_save = [&](const Frame& f, SavedFrame& s) {
        Frame broken;
        broken.camera = f.camera;
        broken.width = f.width;
        broken.height = f.height;
        preview.attach(broken, s);
    };
    EncoderPoolSettings settings;
    settings.root = dir.path();
    EncoderPool pool(settings, h);
    ASSERT_TRUE(pool.submit(gradient(400, 300, 2000)));
    ASSERT_TRUE(got.wait(1));
    pool.shutdown();
    const SavedFrame& s = got.frames.at(0);
    EXPECT_TRUE(s.preview.empty());
    EXPECT_FALSE(s.preview_error.empty());
    EXPECT_EQ(pool.frames_saved(), 1u);
    EXPECT_EQ(pool.frames_failed(), 0u);
    const test::Pnm full = test::djxl_decode(dir.path() / s.relative_path, dir.path(), 1);
    EXPECT_EQ(full.width, 300u);
    EXPECT_EQ(full.height, 400u);
}

}  // namespace
}  // namespace fg
