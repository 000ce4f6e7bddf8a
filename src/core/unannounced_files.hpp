#pragma once
// Start-up reconcile (issue 9): which saved images never had their CamEvent
// journaled. The worker renames and fsyncs `<root>/<CAM>/<ms>.jxl` first and
// the control thread journals its CamEvent a moment later; a crash in between
// leaves a file nobody hears of. The journal keeps, per camera, the newest
// timestamp it announced (its watermark, core/outbox_journal_codec.hpp `M`);
// every `<ms>.jxl` newer than that gets a recovered CamEvent.
//
// A camera folder without a watermark (a journal from before issue 9, or a
// new outbox folder) gets none: announcing a whole archive again would flood
// the stations. It gets a baseline instead (its newest file, 0 when empty), so
// from then on its files are tracked. A configured camera with neither a
// watermark nor a folder (a new camera, a new root) gets the baseline 0 at
// once: its first image is saved before its first CamEvent is journaled, and
// a crash in between must not leave that image to be taken for an archive.
//
// Pure: the caller lists the folders (io/saved_file_scan.hpp) and publishes.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/time.hpp"

namespace fg {

struct UnannouncedFile {
    std::string camera;
    UnixMs unix_ms = 0;
    std::string name;  ///< "<unix_ms>.jxl"
    bool operator==(const UnannouncedFile&) const = default;
};

struct ReconcilePlan {
    std::vector<UnannouncedFile> to_announce;  ///< cameras by name, each oldest first
    std::map<std::string, UnixMs> baselines;   ///< watermarks to record for unknown cameras
};

/// The timestamp of an image file name "<digits>.jxl" (what the encoder pool writes);
/// nullopt for anything else (temp files, other files, out-of-range numbers).
std::optional<UnixMs> saved_file_timestamp(std::string_view name);

/// announced: camera -> watermark from the journal; listing: camera folder -> file names;
/// cameras: the configured cameras' names (each one's folder is `<root>/<name>`).
ReconcilePlan plan_recovered_events(const std::map<std::string, UnixMs>& announced,
                                    const std::map<std::string, std::vector<std::string>>& listing,
                                    const std::vector<std::string>& cameras);

}  // namespace fg
