#include "tools/bench_table/encoder_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/config.hpp"
#include "core/pixel_pool.hpp"
#include "io/encoder_pool.hpp"
#include "sim/scene_renderer.hpp"
#include "tools/bench_table/machine_info.hpp"

namespace fg::bench {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

JxlSettings default_jxl() {
    const Config::Jxl j = Config{}.jxl;
    return JxlSettings{j.distance, j.effort, resolve_jxl_encoder(j.encoder, j.distance, j.effort)};
}

std::vector<std::string> tower_camera_names() {
    return {"RGB", "ACR", "NIR", "SWIR"};
}

std::vector<CameraFrame> tower_frames(std::uint32_t width, std::uint32_t height) {
    const Config::Sim sim = Config{}.sim;
    SceneParams p;
    p.fov_deg = sim.fov_deg;
    p.smoke_bearing_deg = sim.smoke_bearing_deg;
    std::vector<CameraFrame> out;
    for (const auto& name : tower_camera_names()) {
        CameraFrame f{
            name, name == "RGB" ? PixelFormat::RGB8 : PixelFormat::Mono8, width, height, {}};
        render_scene(p, kHeadingDeg, f.format, width, height, f.pixels);
        out.push_back(std::move(f));
    }
    return out;
}

namespace {

// The copy the daemon's sim camera makes of its cached view, into a buffer of the camera's
// pool (core/pixel_pool) as the camera does: a new buffer per frame would cost this side page
// faults the daemon does not pay (a frame above malloc's 32 MiB mmap threshold is mapped and
// unmapped each time).
Frame copy_of(const CameraFrame& c, PixelPool& spare, UnixMs unix_ms) {
    Frame f;
    f.camera = c.camera;
    f.format = c.format;
    f.width = c.width;
    f.height = c.height;
    f.pixels = spare.take(c.pixels.size());
    std::copy(c.pixels.begin(), c.pixels.end(), f.pixels.bytes().begin());
    f.tag.keep = true;
    f.tag.unix_ms = unix_ms;
    f.tag.heading_deg = kHeadingDeg;
    return f;
}

// Copies and submits the next frame of each camera whose file was saved, off the workers'
// threads (the daemon's copies happen on its camera threads, not on the encoders').
class Feeder {
  public:
    explicit Feeder(const std::vector<CameraFrame>& frames) {
        for (std::size_t i = 0; i < frames.size(); ++i) {
            index_[frames[i].camera] = i;
            spares_.push_back(std::make_shared<PixelPool>(3));  // as SimCamera's
        }
    }
    // Threads: the caller's, before the feeder thread starts.
    Frame first(const std::vector<CameraFrame>& frames, std::size_t i) {
        return copy_of(frames[i], *spares_[i], next_ms_++);
    }
    // Threads: a pool worker.
    void saved(const std::string& camera) {
        const std::lock_guard lock(mutex_);
        due_.push_back(camera);
        wake_.notify_one();
    }
    // Threads: the feeder thread, until stop.
    void run(EncoderPool& pool, const std::vector<CameraFrame>& frames, std::stop_token stop) {
        std::unique_lock lock(mutex_);
        while (!stop.stop_requested()) {
            wake_.wait(lock, stop, [&] { return !due_.empty(); });
            while (!due_.empty()) {
                const std::string camera = due_.front();
                due_.pop_front();
                lock.unlock();
                const std::size_t i = index_.at(camera);
                pool.submit(copy_of(frames[i], *spares_[i], next_ms_++));
                lock.lock();
            }
        }
    }

  private:
    std::map<std::string, std::size_t> index_;
    std::vector<std::shared_ptr<PixelPool>> spares_;  ///< one per camera, index_'s order
    std::mutex mutex_;
    std::condition_variable_any wake_;
    std::deque<std::string> due_;
    UnixMs next_ms_ = 1'700'000'000'000;  // unique names: the pool never has to pick +1
};

}  // namespace

PoolRun run_pool(const std::vector<CameraFrame>& frames, int workers, double warmup_s,
                 double measure_s, const fs::path& root) {
    Feeder feeder(frames);
    std::mutex failure_mutex;
    std::string failure;
    EncoderPoolSettings s;
    s.root = root;
    s.workers = workers;
    s.jxl = default_jxl();
    EncoderPool::Handlers handlers;
    handlers.on_saved = [&](const SavedFrame& f) { feeder.saved(f.camera); };
    handlers.on_failed = [&](const std::string& camera, const std::string& error) {
        const std::lock_guard lock(failure_mutex);
        failure = camera + ": " + error;
    };
    EncoderPool pool(s, std::move(handlers));
    for (std::size_t i = 0; i < frames.size(); ++i)
        for (int k = 0; k < 2; ++k)
            pool.submit(feeder.first(frames, i));
    std::jthread feeding([&](std::stop_token stop) { feeder.run(pool, frames, stop); });
    std::this_thread::sleep_for(std::chrono::duration<double>(warmup_s));
    const auto t0 = SteadyClock::now();
    const std::uint64_t saved0 = pool.frames_saved();
    const double cpu0 = cpu_seconds(::getpid()).value_or(0.0);
    std::this_thread::sleep_for(std::chrono::duration<double>(measure_s));
    const std::uint64_t saved1 = pool.frames_saved();
    const double cpu1 = cpu_seconds(::getpid()).value_or(0.0);
    const double seconds = std::chrono::duration<double>(SteadyClock::now() - t0).count();
    feeding.request_stop();
    feeding.join();
    pool.shutdown();
    PoolRun r{workers,
              static_cast<double>(saved1 - saved0) / seconds,
              saved1 - saved0,
              seconds,
              pool.frames_failed(),
              cpu1 - cpu0};
    std::error_code ec;
    fs::remove_all(root, ec);
    if (r.failed > 0)
        throw std::runtime_error("in-process encoder pool: a frame failed: " + failure);
    return r;
}

namespace {

// The w x h centre of `big` (bw wide), ch bytes a pixel.
std::vector<std::uint8_t> centre_crop(const std::vector<std::uint8_t>& big, std::uint32_t bw,
                                      std::uint32_t bh, std::uint32_t w, std::uint32_t h,
                                      std::size_t ch) {
    std::vector<std::uint8_t> out(std::size_t{w} * h * ch);
    const std::size_t x0 = (bw - w) / 2;
    const std::size_t y0 = (bh - h) / 2;
    for (std::size_t y = 0; y < h; ++y) {
        const auto* row = big.data() + ((y0 + y) * bw + x0) * ch;
        std::copy(row, row + std::size_t{w} * ch, out.data() + y * w * ch);
    }
    return out;
}

}  // namespace

// Every size is a centre crop of one render at the largest size, so each pixel holds the same
// detail: a smaller render of the same field of view would pack more detail into each pixel
// and compress differently, which is not what "linear in pixels" asks about.
std::vector<GrowthPoint> growth(PixelFormat format,
                                const std::vector<std::pair<std::uint32_t, std::uint32_t>>& sizes,
                                int repeats) {
    const Config::Sim sim = Config{}.sim;
    SceneParams p;
    p.fov_deg = sim.fov_deg;
    p.smoke_bearing_deg = sim.smoke_bearing_deg;
    std::uint32_t bw = 0;
    std::uint32_t bh = 0;
    for (const auto& [w, h] : sizes) {
        bw = std::max(bw, w);
        bh = std::max(bh, h);
    }
    std::vector<std::uint8_t> big;
    render_scene(p, kHeadingDeg, format, bw, bh, big);
    JxlFrameEncoder encoder;
    std::vector<GrowthPoint> out;
    for (const auto& [w, h] : sizes) {
        Frame f;
        f.camera = "RGB";
        f.format = format;
        f.width = w;
        f.height = h;
        f.pixels = PixelBuffer(centre_crop(big, bw, bh, w, h, channels(format)));
        std::vector<double> times;
        for (int i = 0; i <= repeats; ++i) {  // the first one warms up and is not counted
            const auto t0 = SteadyClock::now();
            const EncodeResult r = encoder.encode(f, default_jxl());
            const double s = std::chrono::duration<double>(SteadyClock::now() - t0).count();
            if (!r.ok()) throw std::runtime_error("growth: encode failed: " + r.error);
            if (i > 0) times.push_back(s);
        }
        std::sort(times.begin(), times.end());
        out.push_back({w, h, static_cast<double>(w) * h / 1e6, times[times.size() / 2]});
    }
    return out;
}

}  // namespace fg::bench
