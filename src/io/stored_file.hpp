#pragma once
// A saved image opened for sending (image delivery and `fetch`, issue 14), strictly
// beneath the storage root: openat2(2) with RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS, so
// the kernel refuses a name that would leave the root (`..`, an absolute path) and any
// symbolic link on the way, even one created after the name was checked (no window
// between a check and the open). The file must be a regular file.
//
// Threads: any; each call opens its own descriptors. Errors: a text naming the file and
// why (no such file, a symbolic link, not a regular file, the system error); nothing
// throws.

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>

#include "io/unique_fd.hpp"

namespace fg {

struct StoredFile {
    UniqueFd fd;
    std::uint64_t size = 0;
};

/// `relative` under `root`, opened read-only.
std::variant<StoredFile, std::string> open_stored_file(const std::filesystem::path& root,
                                                       const std::string& relative);

struct StoredRead {
    std::string bytes;  ///< the bytes read, or the SHA-256 hex digest
    std::string error;  ///< empty: success
};

/// `size` bytes at `offset` (fewer only when the file is shorter now).
StoredRead read_stored_range(const StoredFile& file, std::uint64_t offset, std::uint64_t size);

/// SHA-256 (lowercase hex, in `bytes`) of the file's first `file.size` bytes.
StoredRead sha256_of_stored(const StoredFile& file);

}  // namespace fg
