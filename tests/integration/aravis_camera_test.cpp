// AravisCamera against real `arv-fake-gv-camera-0.8` processes on loopback,
// inside a private network namespace this test creates (network rule).
// Proves: software-triggered capture with settle frames whose kept frame,
// encoded lossless and decoded by djxl, is the fake's (x + y + frame_id) % 255
// pattern rotated 90 deg CCW; Bayer frames arrive as RGB8; a pixel format the
// camera does not offer is reported naming the camera and what it offers; a
// camera absent at start comes online when it appears; a killed camera is
// reported offline and comes back after a restart.

#include "io/camera/aravis_camera.hpp"

#include <gtest/gtest.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "io/camera/aravis_debayer.hpp"
#include "io/jxl_encoder.hpp"
#include "tests/support/djxl.hpp"
#include "tests/support/fake_camera.hpp"
#include "tests/support/frames.hpp"
#include "tests/support/net_namespace.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const auto* const kNetns = ::testing::AddGlobalTestEnvironment(new test::NetNamespaceEnvironment(
    {"127.0.0.2", "127.0.0.3", "127.0.0.4", "127.0.0.5", "127.0.0.6", "127.0.0.7"}));

// Collects what the camera thread reports; the test thread waits on it.
class Recorder {
  public:
    Camera::Handlers handlers() {
        return {[this](Frame f) {
                    std::lock_guard l(m_);
                    frames_.push_back(std::move(f));
                    cv_.notify_all();
                },
                [this](bool online, const std::string& reason) {
                    std::lock_guard l(m_);
                    states_.emplace_back(online, reason);
                    cv_.notify_all();
                },
                [this](const TriggerTag& t, const std::string& problem) {
                    std::lock_guard l(m_);
                    failures_.emplace_back(t, problem);
                    cv_.notify_all();
                },
                {}};
    }
    /// Waits for a kept frame the camera gave up on: its tag and the problem.
    std::optional<std::pair<TriggerTag, std::string>> next_failure(
        std::chrono::milliseconds timeout) {
        std::unique_lock l(m_);
        if (!cv_.wait_for(l, timeout, [&] { return !failures_.empty(); })) return std::nullopt;
        auto f = failures_.front();
        failures_.pop_front();
        return f;
    }
    std::size_t frames_received() {
        std::lock_guard l(m_);
        return frames_.size();
    }
    std::optional<Frame> next_frame(std::chrono::milliseconds timeout) {
        std::unique_lock l(m_);
        if (!cv_.wait_for(l, timeout, [&] { return !frames_.empty(); })) return std::nullopt;
        Frame f = std::move(frames_.front());
        frames_.pop_front();
        return f;
    }
    /// Waits for a state report with this online value; returns its reason.
    std::optional<std::string> wait_state(bool online, std::chrono::milliseconds timeout) {
        std::unique_lock l(m_);
        std::optional<std::string> found;
        cv_.wait_for(l, timeout, [&] {
            for (auto it = states_.begin(); it != states_.end(); ++it) {
                if (it->first == online) {
                    found = it->second;
                    states_.erase(states_.begin(), it + 1);
                    return true;
                }
            }
            return false;
        });
        return found;
    }

  private:
    std::mutex m_;
    std::condition_variable cv_;
    std::deque<Frame> frames_;
    std::deque<std::pair<bool, std::string>> states_;
    std::deque<std::pair<TriggerTag, std::string>> failures_;
};

CameraConfig config_for(const std::string& name, const std::string& address, std::uint32_t w,
                        std::uint32_t h) {
    CameraConfig c;
    c.name = name;
    c.backend = CameraBackend::Aravis;
    c.device_id = address;
    c.width = w;
    c.height = h;
    c.exposure_us = 10000;  // with gain 0: the fake's pattern scale is exactly 1
    c.gain = 0;
    c.packet_size = 8000;  // loopback MTU is 64 KiB
    c.frame_timeout_ms = 1000;
    c.reopen_max_s = 0.5;
    return c;
}

TriggerTag tag(std::uint64_t cycle, int index, bool keep) {
    return test::trigger_tag(cycle, index, keep, 0.0, 1765572000000 + static_cast<UnixMs>(cycle));
}

class AravisCameraTest : public ::testing::Test {
  protected:
    test::FakeCamera fake(const std::string& address, const std::string& serial,
                          fs::path genicam = test::project_genicam()) {
        return test::FakeCamera(address, serial, std::move(genicam),
                                dir_.path() / (serial + ".log"));
    }
    test::TempDir dir_{"fg-aravis"};
};

TEST_F(AravisCameraTest, SettleFramesThenKeptFrameIsThePatternAfterLosslessJxlAndRotation) {
    auto cam_proc = fake("127.0.0.2", "FG-ONE");
    cam_proc.start();
    const std::uint32_t w = 320, h = 200;
    // Declared first so it outlives the camera's thread, which calls it until stop().
    Recorder rec;
    AravisCamera cam(config_for("NIR", "127.0.0.2", w, h));
    cam.start(rec.handlers());
    ASSERT_TRUE(rec.wait_state(true, 10s)) << "camera never came online";
    cam.trigger(tag(1, 0, false));
    cam.trigger(tag(1, 1, false));
    cam.trigger(tag(1, 2, true));
    auto f = rec.next_frame(5s);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->tag.cycle, 1u);
    EXPECT_EQ(f->tag.index, 2) << "settle frames must not be delivered";
    ASSERT_EQ(f->width, w);
    ASSERT_EQ(f->height, h);
    ASSERT_EQ(f->format, PixelFormat::Mono8);
    ASSERT_EQ(f->pixels.size(), std::size_t{w} * h);
    EXPECT_FALSE(rec.next_frame(300ms)) << "only the kept frame is delivered";
    const auto c = cam.counters();
    EXPECT_EQ(c.settle_frames, 2u);
    EXPECT_EQ(c.frames_delivered, 1u);
    EXPECT_EQ(c.frame_timeouts + c.frames_incomplete + c.frames_failed, 0u);

    JxlFrameEncoder enc;
    const EncodeResult r = enc.encode(*f, JxlSettings{0.0, 1});
    ASSERT_TRUE(r.ok()) << r.error;
    const test::Pnm decoded = test::djxl_decode(r.bytes, dir_.path(), 1);
    ASSERT_EQ(decoded.channels, 1);
    const std::uint32_t dw = decoded.width, dh = decoded.height;
    const auto& shown = decoded.pixels;
    ASSERT_EQ(dw, h) << "rotated 90 deg CCW: width and height swap";
    ASSERT_EQ(dh, w);
    // The fake draws (x + y + frame_id) % 255; frame_id is unknown, (0,0) gives it.
    const int id = f->pixels[0];
    std::size_t wrong = 0;
    for (std::uint32_t yd = 0; yd < dh; ++yd) {
        for (std::uint32_t xd = 0; xd < dw; ++xd) {
            const std::uint32_t x = w - 1 - yd, y = xd;  // sensor pixel shown at (xd, yd)
            if (shown[std::size_t{yd} * dw + xd] != (x + y + static_cast<std::uint32_t>(id)) % 255)
                ++wrong;
        }
    }
    EXPECT_EQ(wrong, 0u);
    cam.stop();
    EXPECT_FALSE(cam.online());
}

TEST_F(AravisCameraTest, BayerFramesArriveAsRgb8) {
    auto cam_proc = fake("127.0.0.2", "FG-BAYER");
    cam_proc.start();
    CameraConfig cfg = config_for("RGB", "127.0.0.2", 64, 48);
    cfg.pixel_format = PixelFormat::RGB8;
    cfg.sensor_format = "BayerRG8";
    // Declared first so it outlives the camera's thread, which calls it until stop().
    Recorder rec;
    AravisCamera cam(cfg);
    cam.start(rec.handlers());
    ASSERT_TRUE(rec.wait_state(true, 10s));
    cam.trigger(tag(7, 0, true));
    auto f = rec.next_frame(5s);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->format, PixelFormat::RGB8);
    EXPECT_EQ(f->pixels.size(), std::size_t{64} * 48 * 3);
}

// The kept frame's stream buffer leaves with the frame (no copy); a pool buffer takes its
// place on the stream, and the frame's memory comes back once the encoder is done.
TEST_F(AravisCameraTest, AKeptFramesBufferIsReusedOnceTheFrameIsDone) {
    auto cam_proc = fake("127.0.0.2", "FG-REUSE");
    cam_proc.start();
    Recorder rec;
    CameraConfig cfg = config_for("NIR", "127.0.0.2", 64, 48);
    AravisCamera cam(cfg);
    cam.start(rec.handlers());
    ASSERT_TRUE(rec.wait_state(true, 10s));
    const auto at_start = cam.buffer_stats().allocated;
    EXPECT_EQ(at_start, static_cast<std::uint64_t>(cfg.stream_buffers));
    for (std::uint64_t cycle = 1; cycle <= 6; ++cycle) {
        cam.trigger(tag(cycle, 0, true));
        auto f = rec.next_frame(5s);
        ASSERT_TRUE(f) << "cycle " << cycle;
        ASSERT_EQ(f->pixels.size(), std::size_t{64} * 48);
    }  // each frame (and its buffer) is gone before the next trigger
    const PixelPool::Stats s = cam.buffer_stats();
    EXPECT_EQ(s.allocated, at_start + 1) << "only the first hand-over needed new memory";
    EXPECT_EQ(s.reused, 5u);
}

// Frames the encoder has not finished keep their buffers; the stream gets new ones, so
// however long the backlog, the camera never waits for a buffer.
TEST_F(AravisCameraTest, FramesHeldLongerThanTheStreamHasBuffersNeverStarveTheStream) {
    auto cam_proc = fake("127.0.0.2", "FG-HOLD");
    cam_proc.start();
    Recorder rec;
    CameraConfig cfg = config_for("NIR", "127.0.0.2", 64, 48);
    cfg.stream_buffers = 2;
    AravisCamera cam(cfg);
    cam.start(rec.handlers());
    ASSERT_TRUE(rec.wait_state(true, 10s));
    std::vector<Frame> backlog;
    for (std::uint64_t cycle = 1; cycle <= 6; ++cycle) {
        cam.trigger(tag(cycle, 0, true));
        auto f = rec.next_frame(5s);
        ASSERT_TRUE(f) << "cycle " << cycle << " with " << backlog.size() << " frames held";
        backlog.push_back(std::move(*f));
    }
    EXPECT_EQ(cam.counters().frame_timeouts, 0u);
    EXPECT_EQ(cam.buffer_stats().allocated, 2u + 6u);
}

TEST_F(AravisCameraTest, PixelFormatTheCameraLacksIsReportedWithWhatItOffers) {
    auto cam_proc = fake("127.0.0.2", "FG-FMT");
    cam_proc.start();
    CameraConfig cfg = config_for("ACR", "127.0.0.2", 64, 48);
    cfg.pixel_format = PixelFormat::RGB8;
    cfg.sensor_format = "BayerBG8";  // the project's GenICam offers BayerRG8 only
    // Declared first so it outlives the camera's thread, which calls it until stop().
    Recorder rec;
    AravisCamera cam(cfg);
    cam.start(rec.handlers());
    const auto reason = rec.wait_state(false, 10s);
    ASSERT_TRUE(reason);
    EXPECT_NE(reason->find("camera ACR"), std::string::npos) << *reason;
    EXPECT_NE(reason->find("BayerBG8"), std::string::npos) << *reason;
    EXPECT_NE(reason->find("offers BayerRG8, Mono8, RGB8, Mono16"), std::string::npos) << *reason;
    EXPECT_FALSE(cam.online());
    EXPECT_EQ(cam.counters().state_reason, *reason);
}

TEST_F(AravisCameraTest, AbsentAtStartComesOnlineWhenItAppears) {
    // Declared first so it outlives the camera's thread, which calls it until stop().
    Recorder rec;
    AravisCamera cam(config_for("RGB", "127.0.0.3", 64, 48));
    cam.start(rec.handlers());
    const auto reason = rec.wait_state(false, 20s);
    ASSERT_TRUE(reason) << "an absent camera is reported offline";
    EXPECT_NE(reason->find("camera RGB"), std::string::npos) << *reason;
    cam.trigger(tag(1, 0, true));  // offline: dropped and counted, not queued
    EXPECT_EQ(cam.counters().triggers_dropped, 1u);
    auto cam_proc = fake("127.0.0.3", "FG-LATE");
    cam_proc.start();
    ASSERT_TRUE(rec.wait_state(true, 20s)) << "not reopened after the camera appeared";
    cam.trigger(tag(2, 0, true));
    auto f = rec.next_frame(5s);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->tag.cycle, 2u);
    EXPECT_GE(cam.counters().open_failures, 1u);
    cam.stop();  // before the fake goes: closing a live camera does not wait on timeouts
}

TEST_F(AravisCameraTest, KilledCameraGoesOfflineAndComesBackAfterRestart) {
    auto cam_proc = fake("127.0.0.4", "FG-KILL");
    cam_proc.start();
    // Declared first so it outlives the camera's thread, which calls it until stop().
    Recorder rec;
    AravisCamera cam(config_for("NIR", "127.0.0.4", 64, 48));
    cam.start(rec.handlers());
    ASSERT_TRUE(rec.wait_state(true, 10s));
    cam.trigger(tag(1, 0, true));
    ASSERT_TRUE(rec.next_frame(5s));
    cam_proc.kill();
    cam.trigger(tag(2, 0, true));  // the trigger's control call fails on the dead camera
    const auto reason = rec.wait_state(false, 20s);
    ASSERT_TRUE(reason) << "a killed camera is reported offline";
    EXPECT_NE(reason->find("lost"), std::string::npos) << *reason;
    cam_proc.start();
    ASSERT_TRUE(rec.wait_state(true, 30s)) << "not reopened after the restart";
    cam.trigger(tag(3, 0, true));
    auto f = rec.next_frame(5s);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->tag.cycle, 3u);
    EXPECT_EQ(cam.counters().reopens, 1u);
    cam.stop();
}

// Issue 9 item 13: only AravisError was caught; anything else thrown on the camera
// thread (here by the frame handler) terminated the whole process.
TEST_F(AravisCameraTest, AnExceptionOnTheCameraThreadMakesItOfflineAndItReopens) {
    auto cam_proc = fake("127.0.0.5", "FG-THROW");
    cam_proc.start();
    // Declared first so it outlives the camera's thread, which calls it until stop().
    Recorder rec;
    Camera::Handlers h = rec.handlers();
    h.on_frame = [record = h.on_frame](Frame f) {
        if (f.tag.cycle == 1) throw std::runtime_error("handler bug");
        record(std::move(f));
    };
    AravisCamera cam(config_for("SWIR", "127.0.0.5", 64, 48));
    cam.start(std::move(h));
    ASSERT_TRUE(rec.wait_state(true, 10s));
    EXPECT_TRUE(cam.trigger(tag(1, 0, true)));
    const auto reason = rec.wait_state(false, 10s);
    ASSERT_TRUE(reason) << "the camera was not reported offline";
    EXPECT_NE(reason->find("camera SWIR: unexpected error: handler bug"), std::string::npos)
        << *reason;
    ASSERT_TRUE(rec.wait_state(true, 10s)) << "not reopened after the exception";
    EXPECT_TRUE(cam.trigger(tag(2, 0, true)));
    auto f = rec.next_frame(5s);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->tag.cycle, 2u);
    EXPECT_EQ(cam.counters().reopens, 1u);
    cam.stop();
}

// Issue 9 item 6: a kept frame that never arrives complete is given up after its
// retries and reported through on_frame_failed with its tag, so the capture cycle
// stops waiting for it before the gimbal moves on.
TEST_F(AravisCameraTest, AKeptFrameLostOnTheWireIsReportedFailedAfterItsRetries) {
    auto cam_proc = fake("127.0.0.6", "FG-LOSSY");
    cam_proc.lose_packets(1000);  // every stream packet: no frame ever arrives
    cam_proc.start();
    Recorder rec;
    CameraConfig config = config_for("ACR", "127.0.0.6", 64, 48);
    config.frame_timeout_ms = 300;
    config.frame_retries = 1;
    AravisCamera cam(config);
    cam.start(rec.handlers());
    ASSERT_TRUE(rec.wait_state(true, 10s));
    ASSERT_TRUE(cam.trigger(tag(7, 0, true)));
    const auto failure = rec.next_failure(10s);
    ASSERT_TRUE(failure) << "on_frame_failed was not called";
    EXPECT_EQ(failure->first.cycle, 7u);
    EXPECT_TRUE(failure->first.keep);
    EXPECT_FALSE(failure->second.empty());
    const CameraCounters c = cam.counters();
    EXPECT_EQ(c.frames_failed, 1u);
    EXPECT_EQ(c.frame_retries, 1u);
    EXPECT_EQ(c.frame_timeouts + c.frames_incomplete, 2u) << "one try and one retry";
    EXPECT_EQ(c.frames_delivered, 0u);
    EXPECT_EQ(rec.frames_received(), 0u);
    cam.stop();
}

// Issue 11 (cameras: incomplete frames): with a fifth of the stream packets lost on the
// wire, frames arrive incomplete or not at all; the kept frames still come through,
// re-triggered, and the losses are counted.
TEST_F(AravisCameraTest, WithAFifthOfThePacketsLostEveryKeptFrameArrivesByRetries) {
    auto cam_proc = fake("127.0.0.7", "FG-LOSSY20");
    cam_proc.lose_packets(200);
    cam_proc.start();
    Recorder rec;
    CameraConfig config = config_for("RGB", "127.0.0.7", 64, 48);
    config.frame_timeout_ms = 300;
    config.frame_retries = 10;
    AravisCamera cam(config);
    cam.start(rec.handlers());
    ASSERT_TRUE(rec.wait_state(true, 10s));
    constexpr int kFrames = 12;
    for (int i = 1; i <= kFrames; ++i) {
        ASSERT_TRUE(cam.trigger(tag(i, 0, true)));
        const auto f = rec.next_frame(20s);
        ASSERT_TRUE(f) << "kept frame " << i << " never arrived";
        EXPECT_EQ(f->tag.cycle, static_cast<std::uint64_t>(i));
    }
    // The counter is bumped once the handler returned: wait for it, do not race it.
    EXPECT_TRUE(test::wait_until(
        [&] { return cam.counters().frames_delivered == static_cast<std::uint64_t>(kFrames); },
        5s));
    const CameraCounters c = cam.counters();
    EXPECT_EQ(c.frames_failed, 0u);
    EXPECT_GT(c.frame_retries, 0u) << "no packet was lost: the option did nothing";
    EXPECT_EQ(c.frame_retries, c.frame_timeouts + c.frames_incomplete)
        << c.frame_timeouts << " timeouts, " << c.frames_incomplete << " incomplete";
    cam.stop();
}

// Pure: a uniform colour mosaic demosaics to that colour everywhere, for each pattern.
TEST(AravisDebayer, UniformColourSurvivesEveryPattern) {
    const std::uint8_t r = 200, g = 100, b = 30;
    for (auto p : {BayerPattern::RG, BayerPattern::GR, BayerPattern::GB, BayerPattern::BG}) {
        const std::uint32_t w = 6, h = 4;
        const auto rx = (p == BayerPattern::GR || p == BayerPattern::BG) ? 1u : 0u;
        const auto ry = (p == BayerPattern::GB || p == BayerPattern::BG) ? 1u : 0u;
        std::vector<std::uint8_t> mosaic(w * h);
        for (std::uint32_t y = 0; y < h; ++y)
            for (std::uint32_t x = 0; x < w; ++x) {
                const bool rr = (y & 1u) == ry, rc = (x & 1u) == rx;
                mosaic[y * w + x] = rr && rc ? r : (!rr && !rc ? b : g);
            }
        std::vector<std::uint8_t> rgb;
        debayer_bilinear(mosaic.data(), w, h, p, rgb);
        ASSERT_EQ(rgb.size(), std::size_t{w} * h * 3);
        for (std::size_t i = 0; i < rgb.size(); i += 3) {
            EXPECT_EQ(rgb[i], r) << "pattern " << int(p) << " pixel " << i / 3;
            EXPECT_EQ(rgb[i + 1], g);
            EXPECT_EQ(rgb[i + 2], b);
        }
    }
    EXPECT_EQ(bayer_pattern("BayerGB8"), BayerPattern::GB);
    EXPECT_FALSE(bayer_pattern("Mono8"));
}

}  // namespace
}  // namespace fg
