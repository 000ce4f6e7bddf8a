#pragma once
// Storage retention (issue 10; docs/operations.md "Storage retention and a full
// disk"): keeps the images under the storage root within [storage]
// max_total_mb, min_free_mb and max_age_days by deleting the oldest, as
// core/retention_policy.hpp decides.
//
// The index of saved images is built once from the start-up scan
// (io/saved_file_scan.hpp) and kept current: saved() on every write,
// set_undelivered() as CamEvents enter and leave the outbox, and every
// deletion here. Nothing walks the folders after start-up.
//
// Enforced twice: make_room() before each write (an encoder worker, with the
// bytes it is about to write, so the write itself fits), and request_sweep()
// on the daemon's timer (this class's own retention thread: age limits, free
// space taken by others, and the free-space gauge).
//
// Threads: make_room(), saved() and abandoned() run on encoder workers;
// set_undelivered() and request_sweep() on the control thread; stats() from
// any thread. Deleting (unlink) and statvfs happen only on the workers and
// the retention thread, never on the control thread: it only takes a short
// lock on the index. on_error and on_swept run on a worker or the retention
// thread (the daemon posts them). The destructor joins the retention thread.
// Errors: a failed unlink or statvfs goes to on_error; nothing throws.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/operator_command.hpp"  // op::Files, FileListing
#include "core/retention_policy.hpp"
#include "io/saved_file_scan.hpp"  // ListedFile

namespace fg {

struct StorageStats {
    std::uint64_t images_deleted = 0;
    std::uint64_t bytes_deleted = 0;
    std::uint64_t undelivered_deleted = 0;    ///< deleted while their CamEvent was in the outbox
    std::uint64_t used_bytes = 0;             ///< the indexed images' bytes
    std::optional<std::uint64_t> free_bytes;  ///< at the last check; nullopt before / unknown
    bool read_only = false;                   ///< the root's filesystem, at the last check
    std::size_t files = 0;
};

class StorageRetention {
  public:
    struct Handlers {
        std::function<void(const std::string& error)> on_error;
        /// A requested sweep is done (retention thread); may be empty.
        std::function<void(const StorageStats&)> on_swept;
    };

    /// `scan`: the start-up listing of root; only "<digits>.jxl" files are indexed.
    StorageRetention(std::filesystem::path root, RetentionLimits limits,
                     const std::map<std::string, std::vector<ListedFile>>& scan, Handlers handlers);
    ~StorageRetention();
    StorageRetention(const StorageRetention&) = delete;
    StorageRetention& operator=(const StorageRetention&) = delete;

    /// Worker: about to write `bytes`; deletes what the limits need, then reserves them.
    void make_room(std::uint64_t bytes);
    /// Worker: the reserved write is in place as <camera>/<unix_ms>.jxl (undelivered).
    void saved(const std::string& camera, UnixMs unix_ms, std::uint64_t bytes);
    /// Worker: the reserved write failed; nothing was kept.
    void abandoned(std::uint64_t bytes);
    /// Control thread: `file` ("<CAMERA>/<ms>.jxl")'s CamEvent entered or left the outbox.
    void set_undelivered(const std::string& file, bool undelivered);
    /// Control thread (SIGHUP reload): new limits, enforced by a sweep at once.
    void set_limits(RetentionLimits limits);
    /// Any thread: wake the retention thread for one sweep (then on_swept).
    /// `check_writes`: also try to create a file in the root (StorageStats::read_only).
    void request_sweep(bool check_writes = false);
    StorageStats stats() const;
    /// Any thread: a page of the indexed images (the `files` command, core/file_listing.hpp).
    FileListing list(const op::Files& request) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace fg
