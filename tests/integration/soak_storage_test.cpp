// fg-soak's own disk faults (tools/soak; docs/reliability.md, Soak) on a real tmpfs in a
// private mount namespace (root, like the soak): the deleted root, whose every image the
// ledger must know, and the read-only view the storage_readonly fault mounts on the root.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "tests/support/private_tmpfs.hpp"
#include "tests/support/process.hpp"
#include "tools/soak/image_ledger.hpp"
#include "tools/soak/read_only_view.hpp"

namespace fg::soak {
namespace {

namespace fs = std::filesystem;
using fg::test::read_file;

void put(const fs::path& file, const std::string& content) {
    fs::create_directories(file.parent_path());
    fg::test::write_file(file, content);
}

const auto* const kMountNs =
    ::testing::AddGlobalTestEnvironment(new fg::test::MountNamespaceEnvironment);

constexpr std::uint64_t kMiB = 1024 * 1024;

class SoakStorage : public ::testing::Test {
  protected:
    fs::path root() const { return disk_.path() / "images"; }
    // Whether a new file can be created under `folder` (errno kept for the caller).
    static bool can_create(const fs::path& folder) {
        const int fd = ::open((folder / "probe").c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
        if (fd < 0) return false;
        ::close(fd);
        ::unlink((folder / "probe").c_str());
        return true;
    }

    fg::test::TempDir dir_{"fg-soak-storage"};
    fg::test::Tmpfs disk_{dir_.path() / "disk", 4 * kMiB};
};

TEST_F(SoakStorage, DeletingTheRootTakesItAllAndListsEveryImageItHeldSeenBeforeOrNot) {
    put(root() / "RGB" / "100.jxl", "a");
    ImageLedger ledger(disk_.path(), root(), "T01");
    ledger.scan();
    put(root() / "RGB" / "200.jxl", "b");  // saved after the last scan
    put(root() / "NIR" / "300.jxl", "c");
    put(root() / "NIR" / ".300.jxl.tmp", "partial");  // not an image
    put(root() / ".outbox" / "outbox.journal", "j");

    const std::set<std::string> all{"T01/NIR/300.jxl", "T01/RGB/100.jxl", "T01/RGB/200.jxl"};
    EXPECT_EQ(ledger.delete_root(), all);
    EXPECT_FALSE(fs::exists(root()));
    EXPECT_EQ(ledger.deleted_with_root(), all);
    EXPECT_EQ(ledger.ids(), all) << "an image deleted unseen would fail its CamEvent";
    EXPECT_TRUE(fs::is_empty(disk_.path())) << "the renamed-aside root is deleted too";
}

TEST_F(SoakStorage, TheBallastFillsTheFilesystemOutsideTheRootAndIsFreedAgain) {
    fs::create_directories(root());
    ImageLedger ledger(disk_.path(), root(), "T01");
    EXPECT_GE(ledger.fill(), 3 * kMiB);
    EXPECT_EQ(disk_.free_bytes(), 0u);
    EXPECT_TRUE(fs::is_empty(root()));
    ledger.free();
    EXPECT_GE(disk_.free_bytes(), 3 * kMiB);
}

TEST_F(SoakStorage, ARemountReadOnlyIsRefusedWhileAFileIsOpenForWriting) {
    // Why the fault is a read-only view: the daemon always holds its journal open.
    fs::create_directories(root());
    const int fd = ::open((root() / "journal").c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
    ASSERT_GE(fd, 0);
    EXPECT_NE(::mount(nullptr, disk_.path().c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr), 0);
    EXPECT_EQ(errno, EBUSY);
    ::close(fd);
}

TEST_F(SoakStorage, TheReadOnlyViewRefusesNewFilesAndDeletionsUntilReleased) {
    put(root() / "RGB" / "100.jxl", "a");
    const int journal =
        ::open((root() / "journal").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
    ASSERT_GE(journal, 0);
    ReadOnlyView view(root());
    view.engage();  // despite the open journal
    EXPECT_FALSE(can_create(root() / "RGB"));
    EXPECT_EQ(errno, EROFS);
    std::error_code ec;
    EXPECT_FALSE(fs::remove(root() / "RGB" / "100.jxl", ec));
    EXPECT_EQ(ec, std::errc::read_only_file_system);
    struct statvfs st {};
    ASSERT_EQ(::statvfs(root().c_str(), &st), 0);
    EXPECT_TRUE(st.f_flag & ST_RDONLY) << "the daemon's sweep must see it read-only";
    EXPECT_TRUE(can_create(disk_.path())) << "only the root is read-only";
    EXPECT_EQ(::write(journal, "x", 1), 1) << "a descriptor opened before keeps writing";

    view.release();
    EXPECT_FALSE(view.engaged());
    EXPECT_TRUE(can_create(root() / "RGB"));
    EXPECT_EQ(read_file(root() / "journal"), "x");
    EXPECT_TRUE(fs::remove(root() / "RGB" / "100.jxl"));
    ::close(journal);
}

TEST_F(SoakStorage, PruningSkipsWhatAReadOnlyRootRefusesAndDeletesItOnceWritable) {
    // Over half full, so prune deletes announced images.
    put(root() / "RGB" / "100.jxl", std::string(3 * kMiB, 'x'));
    ImageLedger ledger(disk_.path(), root(), "T01");
    ledger.scan();
    const std::set<std::string> announced{"T01/RGB/100.jxl"};
    ReadOnlyView view(root());
    view.engage();
    EXPECT_EQ(ledger.prune(announced), 0u);
    EXPECT_TRUE(ledger.pruned().empty()) << "not deleted: not counted as deleted";
    view.release();
    EXPECT_EQ(ledger.prune(announced), 1u);
    EXPECT_EQ(ledger.pruned(), announced);
    EXPECT_FALSE(fs::exists(root() / "RGB" / "100.jxl"));
}

}  // namespace
}  // namespace fg::soak
