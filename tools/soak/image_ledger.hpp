#pragma once
// fg-soak: every image the daemon saved under the storage root, as CamEvent ids
// (`<tower>/<camera>/<ms>.jxl`), the images the soak itself deleted, and the disk faults'
// helpers (the disk-full ballast, the deleted root).
//
// The root is a folder on a small tmpfs (so "disk full" is quick to reach and the soak
// does not fill the machine), so images whose CamEvent has arrived are deleted once the
// tmpfs is half full, as a station that fetched them would; the ledger remembers every
// one it saw. The root_deleted fault renames the root aside in one step, lists what it
// held and only then deletes it: so every image it deleted is known, even one renamed
// into place during the deletion (after the rename, the daemon's rename into the old
// path fails and the frame is counted failed: it never becomes a file). An image the
// soak deleted stays in ids(): its CamEvent is owed all the same (docs/reliability.md,
// Soak, "Reconciliation").
//
// Threads: the driver's thread only.

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

namespace fg::soak {

class ImageLedger {
  public:
    /// `root`: the storage root, a folder on the filesystem mounted at `mount`; the
    /// ballast and the root's deleted copies go to `mount`, outside the root.
    ImageLedger(std::filesystem::path mount, std::filesystem::path root, std::string tower);

    /// Adds every complete image now under the root (temp files are not images).
    void scan();
    /// Deletes scanned images whose id is in `announced`, if the filesystem is over half
    /// full; returns how many.
    std::size_t prune(const std::set<std::string>& announced);
    /// Every image ever seen, the deleted ones included.
    const std::set<std::string>& ids() const { return ids_; }
    /// The images prune() deleted (each had its CamEvent when deleted).
    const std::set<std::string>& pruned() const { return pruned_; }
    /// The images delete_root() deleted (announced or not).
    const std::set<std::string>& deleted_with_root() const { return with_root_; }

    /// Deletes the whole root (renamed aside, listed, removed); returns the images it
    /// held. Throws std::runtime_error when the root cannot be renamed.
    std::set<std::string> delete_root();

    /// Fills the root's filesystem to the last byte with a ballast file outside the
    /// root; returns the bytes written.
    std::uint64_t fill();
    /// Deletes the ballast.
    void free();

  private:
    /// Adds the images under `root` (camera folders, then `<ms>.jxl`) to ids_, and to
    /// `also` when given.
    void scan_tree(const std::filesystem::path& root, std::set<std::string>* also);

    std::filesystem::path mount_;
    std::filesystem::path root_;
    std::string tower_;
    std::set<std::string> ids_;
    std::set<std::string> on_disk_;  ///< ids scanned and not yet deleted
    std::set<std::string> pruned_;
    std::set<std::string> with_root_;
    int root_deletions_ = 0;
};

/// Whether `name` is an image's final name: digits then ".jxl".
bool is_image_name(const std::string& name);

}  // namespace fg::soak
