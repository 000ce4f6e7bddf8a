#pragma once
// Kept frames -> JPEG XL -> atomic file, on N worker threads fed by bounded
// per-camera queues (when a queue is full its oldest frame is dropped and
// counted). A worker encodes, writes <root>/<CAMERA>/<unix_ms>.jxl atomically
// (temp, fsync, rename, fsync dir) and only then reports the file.
// Workers take frames round robin across cameras (core/frame_queue.hpp), so a
// busy camera cannot starve the others. If <unix_ms>.jxl already exists the
// worker tries <unix_ms + 1>, +2, ... (never overwriting); SavedFrame carries
// the name actually used.
//
// Threads: submit(), close() and the counters may be called from any thread; every
// handler (on_started, before_write, after_save, on_saved, write_failed, on_failed) runs on
// a worker thread (the app posts them onto its loop). shutdown() and the destructor join
// the workers: never call them from a handler. Errors: an encode or write failure goes to
// on_failed and is counted; the worker goes on.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/frame.hpp"
#include "io/jxl_encoder.hpp"  // JxlSettings
#include "io/posix_file.hpp"   // FileOps

namespace fg {

struct SavedFrame {
    std::string camera;
    UnixMs unix_ms = 0;  ///< equals the file's name
    double heading_deg = 0.0;
    std::uint64_t cycle = 0;
    std::string relative_path;  ///< "<CAMERA>/<unix_ms>.jxl"
    std::uint64_t bytes = 0;
    std::uint32_t width = 0;  ///< as displayed, after the stored rotation
    std::uint32_t height = 0;
    /// Saved, but a folder fsync failed: the entry may not survive a power cut. Empty: none.
    std::string warning;
    bool clock_trusted = true;  ///< the trigger's TriggerTag::clock_trusted
    /// Issue 14, filled by Handlers::after_save: the Preview payload (empty: none made),
    /// or why it could not be made.
    std::string preview{};
    std::string preview_error{};
    /// Issue 14, [delivery] mode = full: the saved file's SHA-256 (empty: not hashed), or
    /// why it could not be read back.
    std::string sha256{};
    std::string sha256_error{};
};

struct EncoderPoolSettings {
    std::filesystem::path root;
    int workers = 1;        ///< [1, 64]
    int queue_depth = 100;  ///< frames per camera, >= 1
    JxlSettings jxl;
    /// --demo: write this file's bytes instead of encoding (size from the frame).
    std::filesystem::path demo_file;
    /// The writes' system calls (tests make them fail); shared by every worker.
    FileOps file_ops = FileOps::system();
};

class EncoderPool {
  public:
    struct Handlers {
        std::function<void(const SavedFrame&)> on_saved;
        std::function<void(const std::string& camera, const std::string& error)> on_failed;
        /// Optional: a worker took this frame off its queue and is about to encode it.
        std::function<void(const Frame&)> on_started;
        /// Optional: about to write `bytes` (storage retention makes room first).
        std::function<void(std::uint64_t bytes)> before_write;
        /// Optional: that write failed with errno `err` (ENOSPC: disk full; 0: not a system
        /// call); nothing of it was kept. Called before on_failed.
        std::function<void(std::uint64_t bytes, int err)> write_failed;
        /// Optional: the file is saved; may add to `saved` (a preview, io/preview_encoder)
        /// before on_saved reports it. Must not throw.
        std::function<void(const Frame& frame, SavedFrame& saved)> after_save;
    };

    /// Starts the workers and removes temp files a crash left under root. Throws
    /// std::invalid_argument for bad settings and std::runtime_error for an unreadable
    /// demo_file (start-up errors).
    EncoderPool(EncoderPoolSettings settings, Handlers handlers);
    ~EncoderPool();  ///< calls shutdown()
    EncoderPool(const EncoderPool&) = delete;
    EncoderPool& operator=(const EncoderPool&) = delete;

    /// Queues a frame (moved; the pool owns it). Returns false, dropping it, after close().
    bool submit(Frame frame);
    /// Stop accepting and discard the queued frames without waiting; frames being written
    /// are finished. Returns how many were discarded. Safe from any thread, also handlers.
    std::size_t close();
    /// Finish the frames being written, discard the queued ones; returns how many were discarded.
    std::size_t shutdown();

    std::uint64_t frames_dropped() const;  ///< queue overflow (oldest dropped)
    std::uint64_t frames_saved() const;    ///< files written and reported with on_saved
    std::uint64_t frames_failed() const;   ///< encode or write errors reported with on_failed
    /// Live reload: frames a worker takes from now on are encoded with `jxl`. Any thread.
    void set_jxl(JxlSettings jxl);
    std::map<std::string, std::size_t> queue_depths() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace fg
