#pragma once
// Test support: small filesystems of a chosen size (a tmpfs) that only this
// test process and its children see: a private mount namespace, entered once
// before any thread starts (unshare() moves only the calling thread; the
// daemons the test spawns from it inherit the namespace), and a tmpfs mounted
// on a test folder for one test. Needs root (CAP_SYS_ADMIN), like the CI.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

namespace fg::test {

/// unshare(CLONE_NEWNS) and make every mount private, so nothing mounted here
/// propagates back to the host. Throws std::runtime_error saying what failed.
void enter_private_mount_namespace();

/// A gtest environment that enters the namespace in SetUp (on the main thread,
/// before any test). Register with ::testing::AddGlobalTestEnvironment.
class MountNamespaceEnvironment : public ::testing::Environment {
  public:
    void SetUp() override;
};

/// A tmpfs of `bytes` mounted on `folder` (created if missing) for this object's
/// life; unmounted (lazily) on destruction. Throws std::runtime_error.
class Tmpfs {
  public:
    Tmpfs(std::filesystem::path folder, std::uint64_t bytes);
    ~Tmpfs();
    Tmpfs(const Tmpfs&) = delete;
    Tmpfs& operator=(const Tmpfs&) = delete;
    const std::filesystem::path& path() const { return folder_; }
    /// Bytes free on it now (statvfs).
    std::uint64_t free_bytes() const;

  private:
    std::filesystem::path folder_;
};

}  // namespace fg::test
