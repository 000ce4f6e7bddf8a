#pragma once
// fg-bench-table: the encoder in one process, without the daemon: the pipeline ratio's
// denominator, the encoder scaling (the real EncoderPool at 1 and 2 workers: encode, temp
// file, fsync, rename, folder fsync, as the daemon writes) and the growth of the encode time
// with the frame's size (one JxlFrameEncoder, one thread).
//
// Both use the daemon's default [jxl] settings (today the `fast` encoder) and the simulated
// scene the daemon's sim cameras draw, at the heading the daemon's run points at.
// Threads: the caller's; run_pool starts the pool's workers and one feeder thread.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "io/jxl_encoder.hpp"

namespace fg::bench {

/// The heading every run points the gimbal at (and the in-process frames show).
inline constexpr double kHeadingDeg = 118.0;

struct CameraFrame {
    std::string camera;
    PixelFormat format = PixelFormat::Mono8;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels;
};

/// The daemon's default encoder settings, resolved (auto -> fast for lossless effort 1).
JxlSettings default_jxl();
/// The four tower cameras of issue 12: RGB (RGB8) and ACR, NIR, SWIR (Mono8), w x h each.
std::vector<std::string> tower_camera_names();
std::vector<CameraFrame> tower_frames(std::uint32_t width, std::uint32_t height);

struct PoolRun {
    int workers = 0;
    double frames_per_s = 0.0;
    std::uint64_t frames = 0;  ///< saved in the measured window
    double seconds = 0.0;      ///< the measured window
    std::uint64_t failed = 0;
    double cpu_s = 0.0;  ///< this process's utime + stime over the measured window
};

/// Keeps every camera's queue at two frames (a copy of its frame each, as the daemon's sim
/// camera copies its cached view) for warmup_s, then counts files saved for measure_s.
/// Files go under root (removed afterwards).
PoolRun run_pool(const std::vector<CameraFrame>& frames, int workers, double warmup_s,
                 double measure_s, const std::filesystem::path& root);

struct GrowthPoint {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    double megapixels = 0.0;
    double seconds_per_frame = 0.0;  ///< the median of `repeats` encodes, one thread
};
std::vector<GrowthPoint> growth(PixelFormat format,
                                const std::vector<std::pair<std::uint32_t, std::uint32_t>>& sizes,
                                int repeats);

}  // namespace fg::bench
