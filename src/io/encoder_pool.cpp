#include "io/encoder_pool.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "core/frame_queue.hpp"
#include "io/atomic_writer.hpp"
#include "io/thread_name.hpp"
#include "io/thread_priority.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;

// How many later names (<unix_ms>+1, +2, ...) a worker tries before giving up on a frame.
constexpr int kMaxNameAttempts = 1000;

std::vector<std::uint8_t> read_demo_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes;
    if (in) bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) {
        throw std::runtime_error("cannot read demo file " + path.string() + ": " +
                                 std::error_code(errno, std::generic_category()).message());
    }
    if (bytes.empty()) throw std::runtime_error("demo file " + path.string() + " is empty");
    return bytes;
}

/// The camera name becomes a folder under root: refuse anything that could escape it.
std::string check_camera_name(const std::string& camera) {
    if (camera.empty() || camera.front() == '.' || camera.find('/') != std::string::npos ||
        camera.find('\0') != std::string::npos) {
        return "camera name '" + camera +
               "' cannot be a folder name: it must be non-empty, not start with '.' and "
               "contain no '/'";
    }
    return {};
}

EncoderPoolSettings checked(EncoderPoolSettings s) {
    if (s.root.empty()) throw std::invalid_argument("encoder pool: storage root is empty");
    if (s.workers == 0)
        s.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (s.workers < 1 || s.workers > 64) {
        throw std::invalid_argument("encoder pool: workers = " + std::to_string(s.workers) +
                                    ", allowed 0 (one per core) to 64");
    }
    if (s.queue_depth < 1) {
        throw std::invalid_argument("encoder pool: queue_depth = " + std::to_string(s.queue_depth) +
                                    ", allowed 1 or more");
    }
    if (std::string err = validate_jxl_settings(s.jxl); !err.empty()) {
        throw std::invalid_argument("encoder pool: " + err);
    }
    return s;
}

}  // namespace

struct EncoderPool::Impl {
    Impl(EncoderPoolSettings s, Handlers h)
        : settings(checked(std::move(s))),
          handlers(std::move(h)),
          queue(static_cast<std::size_t>(settings.queue_depth)),
          jxl(settings.jxl) {}

    std::optional<Frame> next_frame();
    void run_worker(JxlFrameEncoder& encoder);
    void process(const Frame& frame, JxlFrameEncoder& encoder, std::vector<std::uint8_t>& encoded);
    void write(const Frame& frame, std::span<const std::uint8_t> bytes);
    void fail(const std::string& camera, const std::string& error);

    const EncoderPoolSettings settings;
    const Handlers handlers;
    std::vector<std::uint8_t> demo_bytes;
    std::vector<std::unique_ptr<JxlFrameEncoder>> encoders;  // one per worker

    mutable std::mutex mu;
    std::condition_variable cv;
    FrameQueue queue;     // guarded by mu
    bool closed = false;  // guarded by mu
    JxlSettings jxl;      // guarded by mu: settings.jxl, or what set_jxl made it
    std::atomic<std::uint64_t> saved{0};
    std::atomic<std::uint64_t> failed{0};

    std::mutex join_mu;  // one shutdown() joins at a time
    std::vector<std::jthread> workers;
};

std::optional<Frame> EncoderPool::Impl::next_frame() {
    std::unique_lock lock(mu);
    cv.wait(lock, [this] { return closed || queue.has_ready(); });
    if (closed) return std::nullopt;
    return queue.pop_next();
}

void EncoderPool::Impl::run_worker(JxlFrameEncoder& encoder) {
    std::vector<std::uint8_t> encoded;  // the codestream, its memory reused frame after frame
    while (std::optional<Frame> frame = next_frame()) {
        try {
            process(*frame, encoder, encoded);
        } catch (const std::exception& e) {
            // Only a handler or an allocation can throw here; the worker must survive it.
            fail(frame->camera, std::string("encoder worker: ") + e.what());
        }
        // After on_saved: the camera's next file is renamed (and announced) after this one.
        {
            std::lock_guard lock(mu);
            queue.finished(frame->camera);
        }
        cv.notify_all();  // a worker may be waiting for this camera's next frame
    }
}

void EncoderPool::Impl::process(const Frame& frame, JxlFrameEncoder& encoder,
                                std::vector<std::uint8_t>& encoded) {
    if (handlers.on_started) handlers.on_started(frame);
    if (std::string err = check_camera_name(frame.camera); !err.empty()) {
        return fail(frame.camera, err);
    }
    if (!demo_bytes.empty()) return write(frame, demo_bytes);
    JxlSettings current;
    {
        std::lock_guard lock(mu);  // set_jxl may change it from the control thread
        current = jxl;
    }
    if (std::string err = encoder.encode(frame, current, encoded); !err.empty()) {
        return fail(frame.camera, err);
    }
    write(frame, encoded);
}

void EncoderPool::Impl::write(const Frame& frame, std::span<const std::uint8_t> bytes) {
    if (handlers.before_write) handlers.before_write(bytes.size());
    for (int attempt = 0; attempt < kMaxNameAttempts; ++attempt) {
        const UnixMs unix_ms = frame.tag.unix_ms + attempt;
        const std::string relative = frame.camera + "/" + std::to_string(unix_ms) + ".jxl";
        const WriteOutcome out =
            write_file_atomically(settings.root / relative, bytes, settings.file_ops);
        if (out.status == WriteStatus::Exists) continue;  // never reuse a name: try the next ms
        if (!out.ok()) {
            if (handlers.write_failed) handlers.write_failed(bytes.size(), out.err);
            return fail(frame.camera, out.error);
        }

        const DisplayedSize size = displayed_size(frame);
        SavedFrame saved_frame{frame.camera,    unix_ms,     frame.tag.heading_deg,
                               frame.tag.cycle, relative,    bytes.size(),
                               size.width,      size.height, out.warning};
        saved_frame.clock_trusted = frame.tag.clock_trusted;
        if (handlers.after_save) handlers.after_save(frame, saved_frame);
        ++saved;
        if (handlers.on_saved) handlers.on_saved(saved_frame);
        return;
    }
    if (handlers.write_failed) handlers.write_failed(bytes.size(), EEXIST);
    fail(frame.camera, "no free file name for camera " + frame.camera + " from " +
                           std::to_string(frame.tag.unix_ms) + ".jxl to +" +
                           std::to_string(kMaxNameAttempts - 1) + " ms under " +
                           settings.root.string());
}

void EncoderPool::Impl::fail(const std::string& camera, const std::string& error) {
    ++failed;
    if (handlers.on_failed) handlers.on_failed(camera, error);
}

EncoderPool::EncoderPool(EncoderPoolSettings settings, Handlers handlers)
    : impl_(std::make_unique<Impl>(std::move(settings), std::move(handlers))) {
    Impl& impl = *impl_;
    if (!impl.settings.demo_file.empty()) impl.demo_bytes = read_demo_file(impl.settings.demo_file);
    remove_stale_temp_files(impl.settings.root);
    for (int i = 0; i < impl.settings.workers; ++i) {
        impl.encoders.push_back(std::make_unique<JxlFrameEncoder>());
    }
    for (std::size_t i = 0; i < impl.encoders.size(); ++i) {
        impl.workers.emplace_back([&impl, i, enc = impl.encoders[i].get()] {
            name_this_thread("fg-encode-" + std::to_string(i));
            if (auto refused = make_this_thread_bulk())
                spdlog::warn("encoder worker {}: stays at the normal priority: {}", i, *refused);
            impl.run_worker(*enc);
        });
    }
}

EncoderPool::~EncoderPool() {
    shutdown();
}

bool EncoderPool::submit(Frame frame) {
    std::optional<Frame> dropped;  // freed after the lock is released
    {
        std::lock_guard lock(impl_->mu);
        if (impl_->closed) return false;
        dropped = impl_->queue.push(std::move(frame));
    }
    impl_->cv.notify_one();
    return true;
}

std::size_t EncoderPool::close() {
    std::size_t discarded = 0;
    {
        std::lock_guard lock(impl_->mu);
        if (impl_->closed) return 0;
        impl_->closed = true;
        discarded = impl_->queue.clear();
    }
    impl_->cv.notify_all();
    return discarded;
}

std::size_t EncoderPool::shutdown() {
    const std::size_t discarded = close();
    std::lock_guard lock(impl_->join_mu);
    for (auto& worker : impl_->workers) {
        if (worker.joinable()) worker.join();
    }
    return discarded;
}

std::uint64_t EncoderPool::frames_dropped() const {
    std::lock_guard lock(impl_->mu);
    return impl_->queue.dropped();
}

std::uint64_t EncoderPool::frames_saved() const {
    return impl_->saved.load();
}

std::uint64_t EncoderPool::frames_failed() const {
    return impl_->failed.load();
}

void EncoderPool::set_jxl(JxlSettings jxl) {
    std::lock_guard lock(impl_->mu);
    impl_->jxl = jxl;
}

std::map<std::string, std::size_t> EncoderPool::queue_depths() const {
    std::lock_guard lock(impl_->mu);
    return impl_->queue.depths();
}

}  // namespace fg
