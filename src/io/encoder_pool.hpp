#pragma once
// Kept frames -> JPEG XL -> atomic file, on N worker threads fed by bounded
// per-camera queues (when a queue is full its oldest frame is dropped and
// counted). A worker encodes, writes <root>/<CAMERA>/<unix_ms>.jxl atomically
// (temp, fsync, rename, fsync dir) and only then reports the file.
//
// Threads: submit() and the counters may be called from any thread; on_saved
// and on_failed run on a worker thread (the app posts them onto its loop).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/frame.hpp"

namespace fg {

struct JxlSettings {
    double distance = 0.0;  ///< 0 = lossless
    int effort = 1;
};

struct SavedFrame {
    std::string camera;
    UnixMs unix_ms = 0;          ///< equals the file's name
    double heading_deg = 0.0;
    std::uint64_t cycle = 0;
    std::string relative_path;   ///< "<CAMERA>/<unix_ms>.jxl"
    std::uint64_t bytes = 0;
    std::uint32_t width = 0;     ///< as displayed, after the stored rotation
    std::uint32_t height = 0;
};

struct EncoderPoolSettings {
    std::filesystem::path root;
    int workers = 1;
    int queue_depth = 100;
    JxlSettings jxl;
    /// --demo: write this file's bytes instead of encoding (size from the frame).
    std::filesystem::path demo_file;
};

class EncoderPool {
public:
    struct Handlers {
        std::function<void(const SavedFrame&)> on_saved;
        std::function<void(const std::string& camera, const std::string& error)> on_failed;
    };

    EncoderPool(EncoderPoolSettings settings, Handlers handlers);
    ~EncoderPool();  ///< calls shutdown()
    EncoderPool(const EncoderPool&) = delete;
    EncoderPool& operator=(const EncoderPool&) = delete;

    void submit(Frame frame);
    /// Finish the frames being written, discard the queued ones; returns how many were discarded.
    std::size_t shutdown();

    std::uint64_t frames_dropped() const;  ///< queue overflow (oldest dropped)
    std::map<std::string, std::size_t> queue_depths() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace fg
