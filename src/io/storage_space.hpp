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
};

/// nullopt, with `error` set ("statvfs /data: ..."), when it cannot be read.
std::optional<FilesystemSpace> filesystem_space(const std::filesystem::path& folder,
                                                std::string* error = nullptr);

}  // namespace fg
