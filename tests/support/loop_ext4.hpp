#pragma once
// Test support: a small ext4 filesystem in an image file, loop-mounted with
// errors=remount-ro, so a test can make the kernel do what it does after a disk
// I/O error: remount it read-only under a running program (ext4's
// trigger_fs_error, the same path as a real error). `mount -o remount,ro` is not
// that fault: the kernel refuses it (EBUSY) while a file is open for writing.
// Only inside a private mount namespace (private_tmpfs.hpp); needs root and a
// free loop device.

#include <cstdint>
#include <filesystem>
#include <string>

namespace fg::test {

class LoopExt4 {
  public:
    /// Creates `image` of `bytes`, mkfs.ext4, mounts it on `mount_point`. Throws.
    LoopExt4(std::filesystem::path image, std::filesystem::path mount_point, std::uint64_t bytes);
    ~LoopExt4();
    LoopExt4(const LoopExt4&) = delete;
    LoopExt4& operator=(const LoopExt4&) = delete;

    /// An ext4 error: the kernel remounts it read-only (emergency; no `remount,rw` back).
    void fail();
    /// What an operator does after such an error: detach it (lazily: the program's
    /// open files keep the old one), e2fsck the image and mount it again, writable.
    void repair_and_remount();
    const std::filesystem::path& path() const { return mount_point_; }

  private:
    void mount();
    std::filesystem::path image_;
    std::filesystem::path mount_point_;
};

}  // namespace fg::test
