#pragma once
// The panorama (issue 14, docs/delivery.md "Panorama"): after each completed lap of a
// [sweep] headings plan, per camera, one 360-degree strip of the lap's frames, each
// shrunk and placed at its stop's heading (core/panorama_layout), lossy JPEG XL like a
// preview, saved atomically as <root>/panorama/<camera>/<ms>.jxl; the newest
// [delivery] panorama_keep of each camera are kept, older ones deleted after each save.
//
// The encoder pool calls offer() on the worker that just saved a frame (after the
// preview). It shrinks the frame to its tile there; when the tile completes the camera's
// lap (core/panorama_lap) the same worker composes, encodes and saves the strip and
// offer() returns it, for the control thread to publish. A camera's frames reach it in
// the order they were saved (the pool works on one frame per camera at a time).
//
// Threads: offer() on encoder workers, several at once (per-camera state behind one
// mutex, held only to file a tile, never across the shrink, encode or write); set() and
// settings() from any thread. Errors: offer() never throws; a tile or strip that cannot
// be made or saved comes back as MadePanorama::error.

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "core/panorama_lap.hpp"
#include "io/encoder_pool.hpp"  // SavedFrame
#include "io/panorama_strip.hpp"
#include "io/posix_file.hpp"  // FileOps

namespace fg {

struct PanoramaSettings {
    bool enabled = true;              ///< [delivery] panorama
    std::uint32_t tile_height = 256;  ///< [delivery] panorama_height, px
    std::size_t keep = 48;            ///< [delivery] panorama_keep, per camera
    std::vector<double> stops;        ///< the headings plan's headings; empty: none (firmware)
    bool operator==(const PanoramaSettings&) const = default;
};

/// Lossy like a preview: distance 2 at libjxl's effort 3 (io/preview_encoder).
inline constexpr double kPanoramaDistance = 2.0;

struct MadePanorama {
    std::string camera;
    UnixMs unix_ms = 0;         ///< the newest tile's image: the file's name
    std::string relative_path;  ///< "panorama/<camera>/<ms>.jxl"; empty when not saved
    std::string payload;        ///< the Panorama message (core/panorama_message)
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::size_t tiles = 0;  ///< stops that had a frame this lap
    std::uint64_t lap = 0;  ///< this camera's panoramas since start, from 1
    std::string warning;    ///< saved, but a folder fsync or an old file's deletion failed
    std::string error;      ///< not made: a tile or the strip failed; empty on success
};

class PanoramaMaker {
  public:
    /// Removes temp files a crash left under <root>/panorama/<camera>/.
    PanoramaMaker(std::filesystem::path root, PanoramaSettings settings,
                  FileOps file_ops = FileOps::system());

    /// Live reload. A change of the stops or the tile height starts every lap afresh
    /// (their tiles would not fit the new strip). Any thread.
    void set(PanoramaSettings settings);
    PanoramaSettings settings() const;

    /// After `frame` was saved as `saved`: files its tile; a strip when this completed a
    /// lap, or an error for a tile or strip that failed. Encoder worker; never throws.
    std::optional<MadePanorama> offer(const Frame& frame, const SavedFrame& saved);

  private:
    struct CameraLap {
        explicit CameraLap(std::size_t stops) : lap(stops) {}
        PanoramaLap lap;
        std::map<std::size_t, PanoramaTile> tiles;  ///< by plan stop
        std::uint64_t laps = 0;
    };
    MadePanorama finish(const std::string& camera, const PanoramaSettings& s,
                        std::map<std::size_t, PanoramaTile> tiles, std::uint64_t lap);

    const std::filesystem::path dir_;  ///< <root>/panorama
    const FileOps file_ops_;
    mutable std::mutex mu_;
    PanoramaSettings settings_;                 // guarded by mu_
    std::uint64_t generation_ = 0;              // guarded by mu_: bumped when laps restart
    std::map<std::string, CameraLap> cameras_;  // guarded by mu_
};

/// Deletes the oldest "<digits>.jxl" files of `folder` until `keep` remain. Returns the
/// first error ("" when none); a folder that cannot be listed deletes nothing.
std::string prune_panoramas(const std::filesystem::path& folder, std::size_t keep);

}  // namespace fg
