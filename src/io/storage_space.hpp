#pragma once
// The free space of the filesystem holding a folder (statvfs), for retention's
// min_free_mb and Status storage.free_mb.
//
// Threads: free function, no state; may block on a sick filesystem, so the
// daemon calls it on an encoder worker or the retention thread, never on the
// control thread.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace fg {

struct FilesystemSpace {
    std::uint64_t free_bytes = 0;   ///< available to an unprivileged writer (f_bavail)
    std::uint64_t total_bytes = 0;  ///< the filesystem's size
    bool read_only = false;         ///< mounted (or remounted by the kernel) read-only
};

/// Whether a file can be created (and removed again) in `folder`: false only when
/// the filesystem refuses writes (EROFS), which statvfs does not always show (ext4's
/// emergency read-only after an error). Any other failure is not this question's.
bool accepts_writes(const std::filesystem::path& folder);

/// nullopt, with `error` set ("statvfs /data: ..."), when it cannot be read.
std::optional<FilesystemSpace> filesystem_space(const std::filesystem::path& folder,
                                                std::string* error = nullptr);

}  // namespace fg
