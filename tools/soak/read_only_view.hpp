#pragma once
// fg-soak: the storage_readonly fault. A read-only clone of the mount under `folder`
// attached on top of `folder` itself, so every path under it resolves to a read-only
// mount: creating, renaming or deleting a file there fails with EROFS, and statvfs says
// ST_RDONLY, as on a filesystem remounted read-only. Released by detaching the clone.
//
// Why not `mount -o remount,ro` of the tmpfs: the kernel refuses it (EBUSY) while any
// file on it is open for writing, and the daemon always holds its outbox journal and its
// instance lock open (tests/support/loop_ext4.hpp says the same of ext4). The clone has
// no writer, so it can be read-only from the start (open_tree + mount_setattr before
// move_mount: no moment in which it is writable). What stays writable: the descriptors
// the daemon opened before the fault (its journal appends still land), which a kernel
// remount after an I/O error would also refuse; the e2e test of that (tests/e2e/
// disk_faults_e2e_test.cpp, an ext4 image) covers the rest.
//
// Only inside the soak's private mount namespace (root). Threads: the driver's only.

#include <filesystem>

namespace fg::soak {

class ReadOnlyView {
  public:
    explicit ReadOnlyView(std::filesystem::path folder) : folder_(std::move(folder)) {}
    ~ReadOnlyView();
    ReadOnlyView(const ReadOnlyView&) = delete;
    ReadOnlyView& operator=(const ReadOnlyView&) = delete;

    /// Mounts the read-only clone on the folder. Throws std::runtime_error naming the
    /// call that failed.
    void engage();
    /// Detaches it (lazily: a descriptor the daemon opened through it stays valid, and
    /// read-only); nothing when not engaged.
    void release();
    bool engaged() const { return engaged_; }

  private:
    std::filesystem::path folder_;
    bool engaged_ = false;
};

}  // namespace fg::soak
