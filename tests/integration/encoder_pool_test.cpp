// EncoderPool with real libjxl and a real filesystem. Workers are held deterministically by a
// gate in on_started (no sleeps): drop-oldest, round-robin fairness and shutdown are observed
// exactly, and every wait is on an event with a timeout.

#include "io/encoder_pool.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/pixel_pool.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr auto kTimeout = 30s;

std::string label(const std::string& camera, UnixMs ms) {
    return camera + std::to_string(ms);
}

/// Everything the pool reports, recorded from worker threads; tests wait on it.
class Recorder {
  public:
    /// Runs on a worker thread. Holds every worker until open() (the gate starts closed).
    void started(const Frame& f) {
        std::unique_lock lock(mu_);
        started_.push_back(label(f.camera, f.tag.unix_ms));
        cv_.notify_all();
        cv_.wait(lock, [this] { return open_; });
    }
    /// Runs on a worker thread, after the file is complete: check it is really there.
    void saved(const fs::path& root, const SavedFrame& s) {
        std::error_code ec;
        const bool on_disk = fs::file_size(root / s.relative_path, ec) == s.bytes && !ec;
        std::lock_guard lock(mu_);
        saved_.push_back(s);
        if (!on_disk) saved_before_complete_ = true;
        cv_.notify_all();
    }
    void failed(const std::string& camera, const std::string& error) {
        std::lock_guard lock(mu_);
        failed_.emplace_back(camera, error);
        cv_.notify_all();
    }
    void open() {
        std::lock_guard lock(mu_);
        open_ = true;
        cv_.notify_all();
    }
    bool wait_started(std::size_t n) {
        return wait([&] { return started_.size() >= n; });
    }
    bool wait_saved(std::size_t n) {
        return wait([&] { return saved_.size() >= n; });
    }
    bool wait_failed(std::size_t n) {
        return wait([&] { return failed_.size() >= n; });
    }

    std::vector<std::string> started_labels() {
        std::lock_guard lock(mu_);
        return started_;
    }
    std::vector<SavedFrame> saved_frames() {
        std::lock_guard lock(mu_);
        return saved_;
    }
    std::vector<std::pair<std::string, std::string>> failures() {
        std::lock_guard lock(mu_);
        return failed_;
    }
    bool saved_before_complete() {
        std::lock_guard lock(mu_);
        return saved_before_complete_;
    }

  private:
    template <class Pred>
    bool wait(Pred pred) {
        std::unique_lock lock(mu_);
        return cv_.wait_for(lock, kTimeout, pred);
    }
    std::mutex mu_;
    std::condition_variable cv_;
    bool open_ = false;
    bool saved_before_complete_ = false;
    std::vector<std::string> started_;
    std::vector<SavedFrame> saved_;
    std::vector<std::pair<std::string, std::string>> failed_;
};

Frame make_frame(const std::string& camera, UnixMs ms, PixelFormat format = PixelFormat::Mono8,
                 Rotation rot = Rotation::Ccw90) {
    Frame f;
    f.camera = camera;
    f.format = format;
    f.width = 24;
    f.height = 16;
    f.rotate = rot;
    f.pixels.resize(std::size_t{f.width} * f.height * static_cast<std::size_t>(channels(format)));
    for (std::size_t i = 0; i < f.pixels.size(); ++i) {
        f.pixels[i] = static_cast<std::uint8_t>(i * 3 + static_cast<std::size_t>(ms));
    }
    f.tag.unix_ms = ms;
    f.tag.cycle = static_cast<std::uint64_t>(ms % 100);
    f.tag.heading_deg = static_cast<double>(ms % 360) + 0.5;
    f.tag.keep = true;
    return f;
}

std::vector<std::string> temp_files_under(const fs::path& root) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.path().extension() == ".tmp") out.push_back(e.path().string());
    }
    return out;
}

class EncoderPoolTest : public ::testing::Test {
  protected:
    /// The pool lives in the fixture so a failed ASSERT cannot leave a worker held at the gate.
    EncoderPool* make_pool(int workers, int depth, bool gated) {
        if (!gated) rec_.open();
        EncoderPoolSettings s;
        s.root = root();
        s.workers = workers;
        s.queue_depth = depth;
        s.demo_file = demo_file_;
        if (file_ops_) s.file_ops = *file_ops_;
        EncoderPool::Handlers h;
        h.on_saved = [this](const SavedFrame& f) { rec_.saved(root(), f); };
        h.on_failed = [this](const std::string& c, const std::string& e) { rec_.failed(c, e); };
        h.on_started = [this](const Frame& f) { rec_.started(f); };
        pool_ = std::make_unique<EncoderPool>(std::move(s), std::move(h));
        return pool_.get();
    }
    void TearDown() override {
        rec_.open();
        pool_.reset();
    }
    fs::path root() const { return dir_.path() / "images"; }

    test::TempDir dir_{"fg-pool-test"};
    Recorder rec_;
    fs::path demo_file_;
    std::optional<FileOps> file_ops_;
    std::unique_ptr<EncoderPool> pool_;
};

TEST_F(EncoderPoolTest, SavesEveryFrameOnceWithCorrectFields) {
    auto pool = make_pool(2, 100, false);
    std::vector<Frame> frames;
    for (UnixMs ms = 1765572000100; ms < 1765572000103; ++ms) {
        frames.push_back(make_frame("RGB", ms, PixelFormat::RGB8));
        frames.push_back(make_frame("ACR", ms));
        frames.push_back(make_frame("NIR", ms, PixelFormat::Mono8, Rotation::None));
    }
    std::vector<std::pair<std::string, TriggerTag>> sent;  // frames move into the pool
    for (Frame& f : frames) {
        sent.emplace_back(f.camera, f.tag);
        ASSERT_TRUE(pool->submit(std::move(f)));
    }
    ASSERT_TRUE(rec_.wait_saved(frames.size()));
    EXPECT_EQ(pool->shutdown(), 0u);

    const auto saved = rec_.saved_frames();
    ASSERT_EQ(saved.size(), frames.size()) << "a frame was reported twice";
    std::set<std::string> paths;
    for (const SavedFrame& s : saved) {
        paths.insert(s.relative_path);
        const auto it = std::find_if(sent.begin(), sent.end(), [&](const auto& f) {
            return f.first == s.camera && f.second.unix_ms == s.unix_ms;
        });
        ASSERT_NE(it, sent.end()) << s.relative_path;
        EXPECT_EQ(s.relative_path, s.camera + "/" + std::to_string(s.unix_ms) + ".jxl");
        EXPECT_DOUBLE_EQ(s.heading_deg, it->second.heading_deg);
        EXPECT_EQ(s.cycle, it->second.cycle);
        EXPECT_EQ(s.width, s.camera == "NIR" ? 24u : 16u);  // NIR is stored unrotated
        EXPECT_EQ(s.height, s.camera == "NIR" ? 16u : 24u);
        EXPECT_EQ(s.bytes, fs::file_size(root() / s.relative_path));
        const std::string head = test::read_file(root() / s.relative_path).substr(0, 2);
        EXPECT_EQ(head, std::string("\xFF\x0A")) << "not a JPEG XL codestream";
    }
    EXPECT_EQ(paths.size(), frames.size());
    EXPECT_FALSE(rec_.saved_before_complete()) << "on_saved ran before the file was complete";
    EXPECT_TRUE(temp_files_under(root()).empty());
    EXPECT_TRUE(rec_.failures().empty());
    EXPECT_EQ(pool->frames_saved(), frames.size());
    EXPECT_EQ(pool->frames_failed(), 0u);
    EXPECT_EQ(pool->frames_dropped(), 0u);
}

TEST_F(EncoderPoolTest, FullQueueDropsTheOldestFrameAndCountsIt) {
    auto pool = make_pool(1, 2, true);
    pool->submit(make_frame("RGB", 1));
    ASSERT_TRUE(rec_.wait_started(1));  // the worker holds RGB1 at the gate
    pool->submit(make_frame("RGB", 2));
    pool->submit(make_frame("RGB", 3));
    pool->submit(make_frame("RGB", 4));  // queue holds 2: RGB2 goes
    EXPECT_EQ(pool->frames_dropped(), 1u);
    EXPECT_EQ(pool->queue_depths().at("RGB"), 2u);
    rec_.open();
    ASSERT_TRUE(rec_.wait_saved(3));
    pool->shutdown();
    std::vector<UnixMs> saved_ms;
    for (const SavedFrame& s : rec_.saved_frames())
        saved_ms.push_back(s.unix_ms);
    EXPECT_EQ(saved_ms, (std::vector<UnixMs>{1, 3, 4}));
    EXPECT_FALSE(fs::exists(root() / "RGB" / "2.jxl"));
    EXPECT_EQ(pool->queue_depths().at("RGB"), 0u);
}

TEST_F(EncoderPoolTest, WorkersServeCamerasInTurn) {
    auto pool = make_pool(1, 10, true);
    pool->submit(make_frame("ACR", 1));
    ASSERT_TRUE(rec_.wait_started(1));
    // A busy ACR queues first, yet NIR and RGB must not wait behind all of it.
    for (UnixMs ms = 2; ms <= 4; ++ms)
        pool->submit(make_frame("ACR", ms));
    pool->submit(make_frame("NIR", 1));
    pool->submit(make_frame("RGB", 1));
    rec_.open();
    ASSERT_TRUE(rec_.wait_saved(6));
    pool->shutdown();
    EXPECT_EQ(rec_.started_labels(),
              (std::vector<std::string>{"ACR1", "NIR1", "RGB1", "ACR2", "ACR3", "ACR4"}));
}

TEST_F(EncoderPoolTest, CloseFinishesTheFrameInProgressAndDiscardsTheQueue) {
    auto pool = make_pool(1, 10, true);
    pool->submit(make_frame("RGB", 1));
    ASSERT_TRUE(rec_.wait_started(1));
    pool->submit(make_frame("RGB", 2));
    pool->submit(make_frame("RGB", 3));
    pool->submit(make_frame("NIR", 1));
    EXPECT_EQ(pool->close(), 3u);
    EXPECT_FALSE(pool->submit(make_frame("RGB", 4))) << "accepted a frame after close()";
    rec_.open();
    EXPECT_EQ(pool->shutdown(), 0u);  // close() already discarded them
    const auto saved = rec_.saved_frames();
    ASSERT_EQ(saved.size(), 1u);
    EXPECT_EQ(saved[0].relative_path, "RGB/1.jxl");
    EXPECT_TRUE(fs::exists(root() / "RGB" / "1.jxl"));
    EXPECT_EQ(rec_.started_labels(), std::vector<std::string>{"RGB1"});
    EXPECT_TRUE(temp_files_under(root()).empty());
}

TEST_F(EncoderPoolTest, ShutdownWaitsForTheFrameInProgress) {
    auto pool = make_pool(1, 10, true);
    pool->submit(make_frame("RGB", 1));
    ASSERT_TRUE(rec_.wait_started(1));
    std::size_t discarded = 99;
    std::thread stopper([&] { discarded = pool->shutdown(); });
    rec_.open();
    stopper.join();
    // shutdown() returned only after the held frame was written and reported.
    EXPECT_EQ(discarded, 0u);
    ASSERT_EQ(rec_.saved_frames().size(), 1u);
    EXPECT_TRUE(fs::exists(root() / "RGB" / "1.jxl"));
}

TEST_F(EncoderPoolTest, ExistingNameIsNeverReusedTheNextMillisecondIsTaken) {
    fs::create_directories(root() / "RGB");
    test::write_file(root() / "RGB" / "1000.jxl", "older file");
    auto pool = make_pool(1, 10, false);
    pool->submit(make_frame("RGB", 1000));
    pool->submit(make_frame("RGB", 1000));
    ASSERT_TRUE(rec_.wait_saved(2));
    pool->shutdown();
    const auto saved = rec_.saved_frames();
    EXPECT_EQ(saved[0].unix_ms, 1001);
    EXPECT_EQ(saved[0].relative_path, "RGB/1001.jxl");
    EXPECT_EQ(saved[1].unix_ms, 1002);
    EXPECT_EQ(test::read_file(root() / "RGB" / "1000.jxl"), "older file");
}

TEST_F(EncoderPoolTest, EncodeErrorIsReportedAndTheWorkerGoesOn) {
    auto pool = make_pool(1, 10, false);
    Frame bad = make_frame("RGB", 5);
    bad.pixels.resize(7);
    pool->submit(std::move(bad));
    pool->submit(make_frame("RGB", 6));
    ASSERT_TRUE(rec_.wait_failed(1));
    ASSERT_TRUE(rec_.wait_saved(1));
    pool->shutdown();
    const auto failures = rec_.failures();
    EXPECT_EQ(failures[0].first, "RGB");
    EXPECT_NE(failures[0].second.find("7 pixel bytes"), std::string::npos) << failures[0].second;
    EXPECT_EQ(rec_.saved_frames()[0].unix_ms, 6);
    EXPECT_EQ(pool->frames_failed(), 1u);
    EXPECT_FALSE(fs::exists(root() / "RGB" / "5.jxl"));
}

// A frame's memory is its camera's (core/pixel_pool): once the worker is done with the
// frame, saved or failed, the memory is back there for the next frame.
TEST_F(EncoderPoolTest, EveryFramesMemoryGoesBackToItsCameraOnceSavedOrFailed) {
    auto camera_buffers = std::make_shared<PixelPool>(4);
    auto from_camera = [&](UnixMs ms, std::size_t bytes) {
        Frame f = make_frame("RGB", ms);
        PixelBuffer memory = camera_buffers->take(bytes);
        std::copy(f.pixels.data(), f.pixels.data() + std::min(bytes, f.pixels.size()),
                  memory.data());
        f.pixels = std::move(memory);
        return f;
    };
    auto pool = make_pool(1, 10, false);
    pool->submit(from_camera(7, 24 * 16));
    pool->submit(from_camera(8, 5));  // the wrong size: it fails
    ASSERT_TRUE(rec_.wait_saved(1));
    ASSERT_TRUE(rec_.wait_failed(1));
    pool->shutdown();  // joins the worker: it has let go of every frame
    EXPECT_EQ(camera_buffers->stats().idle, 2u);
}

TEST_F(EncoderPoolTest, WriteErrorIsReportedWithErrnoTextAndOtherCamerasGoOn) {
    fs::create_directories(root());
    test::write_file(root() / "RGB", "a file where the RGB folder should be");
    auto pool = make_pool(1, 10, false);
    pool->submit(make_frame("RGB", 1));
    pool->submit(make_frame("NIR", 1));
    ASSERT_TRUE(rec_.wait_failed(1));
    ASSERT_TRUE(rec_.wait_saved(1));
    pool->shutdown();
    const auto failures = rec_.failures();
    EXPECT_EQ(failures[0].first, "RGB");
    EXPECT_NE(failures[0].second.find((root() / "RGB").string()), std::string::npos)
        << failures[0].second;
    EXPECT_EQ(rec_.saved_frames()[0].relative_path, "NIR/1.jxl");
}

TEST_F(EncoderPoolTest, AFailedFolderFsyncAfterTheRenameIsReportedAsSavedWithAWarning) {
    FileOps ops = FileOps::system();
    ops.fsync = [](int fd) {
        struct stat st {};
        if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
            errno = EIO;
            return -1;
        }
        return ::fsync(fd);
    };
    file_ops_ = ops;
    auto pool = make_pool(1, 10, false);
    pool->submit(make_frame("RGB", 5));
    ASSERT_TRUE(rec_.wait_saved(1));
    pool->shutdown();
    EXPECT_TRUE(rec_.failures().empty()) << rec_.failures()[0].second;
    EXPECT_EQ(pool->frames_failed(), 0u);
    const SavedFrame s = rec_.saved_frames()[0];
    EXPECT_EQ(s.relative_path, "RGB/5.jxl");
    EXPECT_NE(s.warning.find("fsync folder " + (root() / "RGB").string() + ": Input/output error"),
              std::string::npos)
        << s.warning;
    EXPECT_TRUE(fs::exists(root() / "RGB" / "5.jxl"));
}

TEST_F(EncoderPoolTest, CameraNameThatWouldLeaveTheRootIsRefused) {
    auto pool = make_pool(1, 10, false);
    pool->submit(make_frame("../escape", 1));
    ASSERT_TRUE(rec_.wait_failed(1));
    pool->shutdown();
    EXPECT_NE(rec_.failures()[0].second.find("camera name '../escape'"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir_.path() / "escape"));
}

TEST_F(EncoderPoolTest, DemoModeWritesTheDemoFileBytesWithTheFrameSize) {
    demo_file_ = dir_.path() / "test_smoke.jxl";
    test::write_file(demo_file_, std::string("\xFF\x0A demo bytes", 13));
    auto pool = make_pool(1, 10, false);
    Frame f = make_frame("RGB", 77);
    f.width = 2464;
    f.height = 2056;
    f.pixels.clear();  // not encoded in demo mode
    pool->submit(std::move(f));
    ASSERT_TRUE(rec_.wait_saved(1));
    pool->shutdown();
    const SavedFrame s = rec_.saved_frames()[0];
    EXPECT_EQ(test::read_file(root() / "RGB" / "77.jxl"), std::string("\xFF\x0A demo bytes", 13));
    EXPECT_EQ(s.bytes, 13u);
    EXPECT_EQ(s.width, 2056u);
    EXPECT_EQ(s.height, 2464u);
}

TEST_F(EncoderPoolTest, StaleTempFilesAreRemovedAtStart) {
    fs::create_directories(root() / "RGB");
    test::write_file(root() / "RGB" / ".1.jxl.a1b2c3.tmp", "left by a crash");
    make_pool(1, 10, false);  // the constructor cleans up
    EXPECT_FALSE(fs::exists(root() / "RGB" / ".1.jxl.a1b2c3.tmp"));
}

TEST_F(EncoderPoolTest, BadSettingsFailAtStartNamingTheSetting) {
    auto make = [&](EncoderPoolSettings s) { EncoderPool pool(std::move(s), {}); };
    EncoderPoolSettings good;
    good.root = root();
    auto with = [&](auto change) {
        EncoderPoolSettings s = good;
        change(s);
        return s;
    };
    EXPECT_THROW(make(with([](auto& s) { s.workers = -1; })), std::invalid_argument);
    EXPECT_THROW(make(with([](auto& s) { s.queue_depth = 0; })), std::invalid_argument);
    EXPECT_THROW(make(with([](auto& s) { s.jxl.effort = 10; })), std::invalid_argument);
    EXPECT_THROW(make(with([](auto& s) { s.root.clear(); })), std::invalid_argument);
    try {
        make(with([&](auto& s) { s.demo_file = dir_.path() / "missing.jxl"; }));
        ADD_FAILURE() << "a missing demo file was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("missing.jxl"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fg
