#pragma once
// Small POSIX file helpers shared by the image writer (io/atomic_writer) and
// the outbox journal (io/outbox_store): write everything, fsync a folder, and
// one durable write (temp -> write -> fsync -> rename -> fsync folder) whose
// every step is named in its errors.
//
// FileOps holds the system calls that fail on a sick disk (write, fsync,
// fdatasync), so a test can make them fail on purpose; production code uses
// FileOps::system().
//
// Threads: free functions with no shared state; safe from any thread (a
// FileOps passed in must be safe for the threads that use it).

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace fg {

struct FileOps {
    std::function<ssize_t(int fd, const void* data, std::size_t size)> write;
    std::function<int(int fd)> fsync;
    std::function<int(int fd)> fdatasync;
    /// ::write, ::fsync, ::fdatasync.
    static const FileOps& system();
};

enum class WriteStatus {
    Ok,
    Exists,  ///< the final file already exists and was left untouched: pick another name
    Failed,  ///< I/O error (disk full, permissions, ...): see error
};

struct WriteOutcome {
    WriteStatus status = WriteStatus::Ok;
    /// Empty on Ok; otherwise names the step, the path and the errno text, e.g.
    /// "write /data/RGB/.1765572000123.jxl.a1B2c3.tmp: No space left on device".
    std::string error;
    /// On Ok: the file is in place but a folder fsync failed, so its entry may not
    /// survive a power cut ("fsync folder /data/RGB: Input/output error"). Empty: none.
    std::string warning;
    /// The errno of a failed step (ENOSPC: disk full); 0 when Ok or not from a system call.
    int err = 0;
    bool ok() const { return status == WriteStatus::Ok; }
};

struct DurableTarget {
    std::filesystem::path final_path;
    /// false: never replace an existing final_path (reported as Exists); true: rename over it.
    bool replace = false;
    /// true: a fresh ".<name>.XXXXXX.tmp" next to the file (mkostemps);
    /// false: "<name>.tmp", truncated if a crash left one.
    bool unique_temp = true;
    mode_t mode = 0644;
};

/// The errno's text ("No space left on device").
std::string errno_text(int err);

/// Whether the open file `fd` is still the one named `path` (same device and inode):
/// false when the name was deleted (rm -rf of its folder) or now leads to another file
/// (the filesystem unmounted and a repaired one mounted in its place).
bool still_at_path(int fd, const std::filesystem::path& path);

/// Writes all bytes (retrying short writes and EINTR); returns 0 or the errno.
int write_all(const FileOps& ops, int fd, std::span<const std::uint8_t> bytes);
int write_all(const FileOps& ops, int fd, std::string_view bytes);

/// fsync of a folder, so the entries created or renamed in it survive a power cut. 0 or errno.
int fsync_folder(const FileOps& ops, const std::filesystem::path& folder);

/// mkdir -p, then fsyncs the parent of every folder it created (a new camera folder's
/// entry lives in the root). Returns {error, warning}: error when a folder could not be
/// made, warning when only an fsync failed.
std::pair<std::string, std::string> create_folders(const FileOps& ops,
                                                   const std::filesystem::path& folder);

/// Creates the folder if needed, writes the temp file, fsyncs it, renames it to
/// final_path and fsyncs the folder. On any failure before the rename the temp file is
/// removed and nothing else changed; a failed folder fsync after it is Ok plus a warning.
WriteOutcome write_file_durably(const DurableTarget& target, std::span<const std::uint8_t> bytes,
                                const FileOps& ops = FileOps::system());

/// A warning when `path` is readable by its group or by others (a secret should be
/// 0600); empty when it is not, or cannot be checked.
std::string readable_by_others_warning(const std::filesystem::path& path);

}  // namespace fg
