// The storage root deleted under a running daemon (issue 11, disk faults), at
// the level of the files it holds open: the outbox journal and the instance
// lock notice that the name no longer leads to them, and the journal written
// again from memory is what a restart reads. The e2e test
// (DiskFaults.ADeletedRootIsRecreatedWithItsJournalAndLockAndNothingSavedAfterIsLost)
// shows the daemon doing it.

#include <gtest/gtest.h>

#include <filesystem>

#include "io/instance_lock.hpp"
#include "io/outbox_store.hpp"
#include "io/storage_space.hpp"
#include "tests/support/outbox_seqs.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using test::seqs;
using test::TempDir;

TEST(StorageRootLoss, AJournalDeletedWithItsFolderIsLostAndRewrittenFromMemorySurvivesAReopen) {
    TempDir dir;
    const fs::path ob = dir.path() / "root" / ".outbox";
    {
        OutboxStore store(ob);
        ASSERT_EQ(store.append({1, "t", "one"}, "RGB", 100), "");
        EXPECT_FALSE(store.lost());
        fs::remove_all(dir.path() / "root");
        EXPECT_TRUE(store.lost());
        // Appended now, it would go into the unlinked file: rewrite first.
        ASSERT_EQ(store.rewrite({{1, "t", "one"}, {2, "t", "two"}}, 3), "");
        EXPECT_FALSE(store.lost());
        ASSERT_EQ(store.append({3, "t", "three"}, "RGB", 300), "");
    }
    OutboxStore again(ob);
    EXPECT_EQ(seqs(again.recovered().messages), (std::vector<std::uint64_t>{1, 2, 3}));
    EXPECT_EQ(again.recovered().announced.at("RGB"), 300);
}

TEST(StorageRootLoss, ALockFileDeletedWithItsFolderIsLostAndCanBeTakenAgain) {
    TempDir dir;
    const fs::path root = dir.path() / "root";
    fs::create_directories(root);
    InstanceLock lock(root);
    EXPECT_FALSE(lock.lost());
    fs::remove_all(root);
    EXPECT_TRUE(lock.lost());
    fs::create_directories(root);
    lock = InstanceLock(root);
    EXPECT_FALSE(lock.lost());
    EXPECT_THROW(InstanceLock second(root), InstanceBusy) << "the new lock guards the root again";
}

TEST(StorageRootLoss, AWritableFolderAcceptsWritesAndLeavesNothingBehind) {
    TempDir dir;
    EXPECT_TRUE(accepts_writes(dir.path()));
    EXPECT_TRUE(fs::is_empty(dir.path()));
    // A missing folder is not a read-only filesystem (the root check recreates it).
    EXPECT_TRUE(accepts_writes(dir.path() / "missing"));
}

}  // namespace
}  // namespace fg
