#pragma once
// Files that are either complete or absent (DESIGN.md 2.4): a ground station that globs
// <root>/<CAMERA>/*.jxl, or reads a file named in a CamEvent, never sees a partial image.
//
// write_file_atomically: mkdir -p the folder, write ".<name>.XXXXXX.tmp" in the SAME folder
// (same filesystem, and hidden from *.jxl globs), fsync it, rename it to the final name without
// replacing anything (renameat2 RENAME_NOREPLACE, or link+unlink where unsupported), then fsync
// the folder so the new entry survives a power cut. On any error the temp file is removed.
//
// Threads: free functions with no shared state; safe to call from any thread.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace fg {

enum class WriteStatus {
    Ok,
    Exists,  ///< the final file already exists and was left untouched: pick another name
    Failed,  ///< I/O error (disk full, permissions, ...): see error
};

struct WriteOutcome {
    WriteStatus status = WriteStatus::Ok;
    /// Empty on Ok; otherwise names the path, the step and the errno text, e.g.
    /// "write /data/RGB/.1765572000123.jxl.a1B2c3.tmp: No space left on device".
    std::string error;
    bool ok() const { return status == WriteStatus::Ok; }
};

/// Never throws for I/O errors; never overwrites an existing `final_path`.
WriteOutcome write_file_atomically(const std::filesystem::path& final_path,
                                   std::span<const std::uint8_t> bytes);

/// Whether `name` is one of our temp files (".*.tmp").
bool is_temp_file_name(const std::string& name);

/// Removes the ".*.tmp" files a crash left in `root` and in its direct subfolders (the
/// <root>/<CAMERA>/ layout). Call at start-up, before any writer runs. Returns how many were
/// removed; a missing root removes nothing. Errors on single entries are skipped.
std::size_t remove_stale_temp_files(const std::filesystem::path& root);

}  // namespace fg
