#pragma once
// The saved images under the storage root, as retention needs them: ordered
// oldest first across cameras, with each file's size and whether its CamEvent
// is still in the outbox (undelivered). Built once at start-up from the scan
// (io/saved_file_scan.hpp) and kept current on every save, acknowledgement and
// deletion, so nothing walks the folders per frame.
//
// Pure data structure, no locking: the owner (io/storage_retention.hpp) guards it.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/time.hpp"

namespace fg {

/// One image: <root>/<camera>/<timestamp>.jxl. Ordered by timestamp, then camera.
struct ImageKey {
    UnixMs timestamp = 0;
    std::string camera;
    auto operator<=>(const ImageKey&) const = default;
    bool operator==(const ImageKey&) const = default;
    /// "<camera>/<timestamp>.jxl", relative to the root (what a CamEvent's `file` says).
    std::string relative_path() const;
};

struct ImageEntry {
    std::uint64_t bytes = 0;
    bool undelivered = false;  ///< its CamEvent is still in the outbox (unsent or unacked)
};

class ImageIndex {
  public:
    using Entries = std::map<ImageKey, ImageEntry>;

    /// Adds or replaces the image.
    void add(const ImageKey& key, ImageEntry entry);
    /// Removes it; what it was, or nullopt when it was not there.
    std::optional<ImageEntry> erase(const ImageKey& key);
    /// Marks its CamEvent as in the outbox (true) or gone from it (false); unknown: ignored.
    void set_undelivered(const ImageKey& key, bool undelivered);
    /// Whether no image of the same camera is newer.
    bool is_newest_of_camera(const ImageKey& key) const;

    const Entries& entries() const { return entries_; }  ///< oldest first
    std::uint64_t total_bytes() const { return total_bytes_; }
    std::size_t size() const { return entries_.size(); }

  private:
    Entries entries_;
    std::map<std::string, std::set<UnixMs>> by_camera_;
    std::uint64_t total_bytes_ = 0;
};

/// The key of "<camera>/<digits>.jxl" (a CamEvent's `file`); nullopt for anything else.
std::optional<ImageKey> image_key_of(const std::string& relative_path);

}  // namespace fg
