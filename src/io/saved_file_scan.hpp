#pragma once
// The disk side of the start-up reconcile (core/unannounced_files.hpp): list
// the camera folders under the storage root, and read what a recovered
// CamEvent needs from a saved image (its size, and its displayed width and
// height from the JPEG XL header, via libjxl's decoder basic info).
//
// Threads: free functions, no shared state; the daemon calls them once at
// start-up on the control thread, before any camera runs.
// Errors: never throw for I/O; unreadable entries are left out of a listing,
// an unreadable header is SavedFileInfo::error.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fg {

/// The camera folders (direct subfolders of root that are not hidden, not symlinks and
/// not <root>/panorama, io/panorama_maker's, which retention leaves alone) and the names of the
/// regular files in each. Empty when root does not exist.
std::map<std::string, std::vector<std::string>> list_camera_folders(
    const std::filesystem::path& root);

struct ListedFile {
    std::string name;
    std::uint64_t bytes = 0;
};

/// The same listing with each regular file's size: the one walk at start-up that both the
/// reconcile (names) and the retention index (sizes) use.
std::map<std::string, std::vector<ListedFile>> scan_camera_folders(
    const std::filesystem::path& root);

/// Only the names of a scan (what the reconcile plans from).
std::map<std::string, std::vector<std::string>> file_names(
    const std::map<std::string, std::vector<ListedFile>>& scan);

struct SavedFileInfo {
    std::uint64_t bytes = 0;
    std::uint32_t width = 0;   ///< as displayed (after the stored orientation); 0 if unknown
    std::uint32_t height = 0;  ///< 0 if unknown
    std::string error;         ///< why width/height are unknown; empty: known
};

/// File size, and the displayed size from the JPEG XL header (the file's first bytes only).
SavedFileInfo inspect_saved_file(const std::filesystem::path& file);

}  // namespace fg
