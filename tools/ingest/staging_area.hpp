#pragma once
// The staging area on disk (ingest_layout.hpp names it; docs/ingest.md "The staging
// area"): every worker of a group shares it through the archive folder, so each step is
// one atomic filesystem operation that at most one worker can win:
//   - a chunk, the layout and each marker are written to a temp file, fsynced and
//     renamed without replacing (io/posix_file's durable write): a second writer of the
//     same chunk gets Exists, i.e. a duplicate;
//   - a complete file is claimed by renaming its folder to "<ms>.claim.<now>": only one
//     rename of the same folder succeeds;
//   - fetch attempt n is taken by creating "fetch-<n>" without replacing.
// Being on disk before the message callback returns, it is the journal that lets a
// restarted (or another) worker finish what a killed one started.
//
// Threads: no state of its own besides the archive path; safe from several threads and
// processes at once (that is the point). Errors are returned as text, never thrown.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/image_chunk.hpp"
#include "ingest_layout.hpp"
#include "ingest_plan.hpp"

namespace fg::ingest {

class StagingArea {
  public:
    explicit StagingArea(std::filesystem::path archive);

    const std::filesystem::path& archive() const { return archive_; }
    std::filesystem::path final_path(const ImageId& id) const;
    std::filesystem::path staging_dir(const ImageId& id) const;
    bool archived(const ImageId& id) const;

    enum class Staged { Added, Duplicate, Archived, Failed };
    struct StageResult {
        Staged what = Staged::Added;
        bool restarted = false;  ///< the chunk brought another layout: the old chunks went
        bool complete = false;   ///< every index of the layout is staged now
        std::string error;       ///< Failed: the step, path and errno text
    };
    /// Stages one parsed chunk of `id` durably (layout first, then the chunk).
    StageResult stage_chunk(const ImageId& id, const ImageChunk& chunk);
    /// The "expected" marker (the CamEvent was seen at `now`); empty or the error.
    std::string mark_expected(const ImageId& id, UnixMs now);

    /// Renames the staging folder to a claim; nullopt when another worker was first.
    std::optional<std::filesystem::path> claim(const ImageId& id, UnixMs now);
    /// Puts a claim's chunks back into the staging folder (a worker died while assembling,
    /// or the archive could not be written), merging with chunks staged since.
    std::string release(const std::filesystem::path& claim_dir, const ImageId& id);
    /// Takes fetch attempt `attempt` (creates "fetch-<attempt>"); false: someone else did.
    bool take_fetch(const ImageId& id, std::uint32_t attempt, UnixMs now);
    /// Moves the staging folder to .ingest/.failed/...; empty or the error.
    std::string give_up(const ImageId& id);
    /// How far the tower's listing was caught up (catch_up.hpp); nullopt: never.
    std::optional<UnixMs> cursor(const std::string& tower) const;
    /// Moves it forward to `until` (never back: another worker may be ahead).
    std::string advance_cursor(const std::string& tower, UnixMs until);
    /// The towers with a folder in the archive (named as a tower may be).
    std::vector<std::string> archived_towers() const;
    /// Removes a staging folder (or a claim) and everything in it.
    void remove(const std::filesystem::path& dir);

    struct Scanned {
        ImageId id;
        std::filesystem::path dir;
        StagedFile file;
    };
    struct Claimed {
        ImageId id;
        std::filesystem::path dir;
        UnixMs at = 0;
    };
    struct Scan {
        std::vector<Scanned> files;
        std::vector<Claimed> claims;
    };
    /// Every staging folder and claim under .ingest/<tower>/<camera>/.
    Scan scan() const;
    /// One staging folder's state (id names the file for the layout).
    StagedFile inspect(const std::filesystem::path& dir, const ImageId& id) const;
    std::optional<ChunkHeader> read_layout(const std::filesystem::path& dir,
                                           const ImageId& id) const;

  private:
    std::filesystem::path archive_;
};

/// The file's text, or nullopt when it cannot be read.
std::optional<std::string> read_small_file(const std::filesystem::path& p);
/// A file's modification time as Unix ms (0 when it cannot be read).
UnixMs mtime_ms(const std::filesystem::path& p);

}  // namespace fg::ingest
