#pragma once
// fg-soak: every image the daemon saved under the storage root, as CamEvent ids
// (`<tower>/<camera>/<ms>.jxl`), and the disk-full fault's ballast.
//
// The root is a small tmpfs (so "disk full" is quick to reach and the soak does not
// fill the machine), so images whose CamEvent has arrived are deleted once the tmpfs is
// half full, as a station that fetched them would; the ledger remembers every one it saw.
//
// Threads: the driver's thread only.

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

namespace fg::soak {

class ImageLedger {
  public:
    ImageLedger(std::filesystem::path root, std::string tower);

    /// Adds every complete image now under the root (temp files are not images).
    void scan();
    /// Deletes scanned images whose id is in `announced`, if the filesystem is over half
    /// full; returns how many.
    std::size_t prune(const std::set<std::string>& announced);
    const std::set<std::string>& ids() const { return ids_; }

    /// Fills the root's filesystem to the last byte with a ballast file outside the
    /// camera folders; returns the bytes written.
    std::uint64_t fill();
    /// Deletes the ballast.
    void free();

  private:
    std::filesystem::path root_;
    std::string tower_;
    std::set<std::string> ids_;
    std::set<std::string> on_disk_;  ///< ids scanned and not yet pruned
};

/// Whether `name` is an image's final name: digits then ".jxl".
bool is_image_name(const std::string& name);

}  // namespace fg::soak
