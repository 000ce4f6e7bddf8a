#pragma once
// Files that are either complete or absent (DESIGN.md 2.4): a ground station that globs
// <root>/<CAMERA>/*.jxl, or reads a file named in a CamEvent, never sees a partial image.
//
// write_file_atomically: mkdir -p the folder (fsyncing the parent of each folder it made),
// write ".<name>.XXXXXX.tmp" in the SAME folder (same filesystem, and hidden from *.jxl globs),
// fsync it, rename it to the final name without replacing anything (renameat2
// RENAME_NOREPLACE, or link+unlink where unsupported), then fsync the folder so the new entry
// survives a power cut (io/posix_file.hpp). On any error before the rename the temp file is
// removed; a folder fsync that fails after it is a written file plus a warning.
//
// Threads: free functions with no shared state; safe to call from any thread.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "io/posix_file.hpp"  // WriteStatus, WriteOutcome, FileOps

namespace fg {

/// Never throws for I/O errors; never overwrites an existing `final_path`.
WriteOutcome write_file_atomically(const std::filesystem::path& final_path,
                                   std::span<const std::uint8_t> bytes,
                                   const FileOps& ops = FileOps::system());

/// Whether `name` is one of the image writer's temp files: ".<digits>.jxl.XXXXXX.tmp".
bool is_temp_file_name(const std::string& name);

/// Removes the image temp files a crash left in the camera folders (the direct, non-hidden
/// subfolders of `root`: the <root>/<CAMERA>/ layout). Nothing else is touched: not the
/// root itself, not hidden folders (the outbox), not deeper folders, not other ".tmp" files.
/// Call at start-up, before any writer runs. Returns how many were removed; a missing root
/// removes nothing. Errors on single entries are skipped.
std::size_t remove_stale_temp_files(const std::filesystem::path& root);

}  // namespace fg
