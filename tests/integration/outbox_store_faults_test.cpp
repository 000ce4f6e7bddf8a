// OutboxStore when the disk fails (issue 9 items 1 and 14): a failed append
// is cut off again so the records after it survive a restart, on a real full
// disk (a tiny tmpfs in a private mount namespace) and with injected write
// and fdatasync errors; a failed compaction leaves no temp file and is not
// retried on every ack; per-camera watermarks survive compaction; a journal
// written before the move to boost::crc_32_type still opens; a start on a full
// disk (issue 10) opens the journal uncompacted instead of failing.

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <memory>

#include "io/outbox_store.hpp"
#include "tests/support/outbox_seqs.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

using test::seqs;

OutboxMessage msg(std::uint64_t seq, std::size_t payload_size = 16) {
    return {seq, "GGS/FWT/T01/CamEvent", std::string(payload_size, 'p')};
}

/// System calls that fail on demand: `partial_then_enospc` writes half of the next buffer
/// for real and then fails with ENOSPC (what a filling disk does); `enospc` fails every write.
struct Faults {
    bool partial_then_enospc = false;
    bool enospc = false;
    bool fdatasync_eio = false;
    bool half_written = false;

    FileOps ops() {
        FileOps o = FileOps::system();
        o.write = [this](int fd, const void* data, std::size_t n) -> ssize_t {
            if (enospc || half_written) {
                half_written = false;
                errno = ENOSPC;
                return -1;
            }
            if (partial_then_enospc) {
                partial_then_enospc = false;
                half_written = true;
                return ::write(fd, data, n / 2);
            }
            return ::write(fd, data, n);
        };
        o.fdatasync = [this](int fd) {
            if (!fdatasync_eio) return ::fdatasync(fd);
            errno = EIO;
            return -1;
        };
        return o;
    }
};

TEST(OutboxStoreFaults, AFailedAppendIsCutOffSoTheAppendsAfterItSurviveARestart) {
    TempDir dir;
    Faults faults;
    {
        OutboxStore store(dir.path(), 1024, faults.ops());
        ASSERT_EQ(store.append(msg(1)), "");
        const auto good = fs::file_size(store.path());
        faults.partial_then_enospc = true;
        const std::string err = store.append(msg(2, 400));
        EXPECT_NE(err.find("write " + store.path().string()), std::string::npos) << err;
        EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
        EXPECT_EQ(fs::file_size(store.path()), good) << "the partial record was not cut off";
        ASSERT_EQ(store.append(msg(3)), "");
        ASSERT_EQ(store.remove(1), "");
        ASSERT_EQ(store.append(msg(4)), "");
    }
    OutboxStore again(dir.path());
    EXPECT_EQ(seqs(again.recovered().messages), (std::vector<std::uint64_t>{3, 4}));
    EXPECT_EQ(again.recovered().damaged_stretches, 0u);
}

TEST(OutboxStoreFaults, AFailedFdatasyncIsCutOffAndReported) {
    TempDir dir;
    Faults faults;
    OutboxStore store(dir.path(), 1024, faults.ops());
    const auto good = fs::file_size(store.path());
    faults.fdatasync_eio = true;
    const std::string err = store.append(msg(1));
    EXPECT_NE(err.find("fdatasync " + store.path().string() + ": Input/output error"),
              std::string::npos)
        << err;
    EXPECT_EQ(fs::file_size(store.path()), good);
}

/// Child with its own mount namespace and a 64 KiB tmpfs. Exit codes: 0 pass, 77 cannot
/// mount (no CAP_SYS_ADMIN), others name the failed expectation (see the test).
int full_disk_child(const fs::path& mnt) {
    if (::unshare(CLONE_NEWNS) != 0) return 77;
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return 77;
    if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0) return 77;
    int rc = 0;
    try {
        {
            OutboxStore store(mnt / "ob");
            if (!store.append(msg(1)).empty()) rc = 1;
            const std::string err = store.append(msg(2, 256 * 1024));  // cannot fit
            if (rc == 0 && err.find("No space left on device") == std::string::npos) rc = 2;
            if (rc == 0 && !store.append(msg(3)).empty()) rc = 3;  // the cut-off freed the space
        }
        OutboxStore again(mnt / "ob");
        if (rc == 0 && seqs(again.recovered().messages) != std::vector<std::uint64_t>{1, 3}) rc = 4;
        if (rc == 0 && again.recovered().damaged_stretches != 0) rc = 5;
    } catch (const std::exception&) {
        rc = 6;
    }
    ::umount2(mnt.c_str(), MNT_DETACH);
    return rc;
}

TEST(OutboxStoreFaults, OnARealFullDiskTheRecordsAroundTheFailedAppendSurviveARestart) {
    TempDir dir;
    const fs::path mnt = dir.path() / "mnt";
    fs::create_directories(mnt);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) ::_exit(full_disk_child(mnt));
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
    EXPECT_EQ(WEXITSTATUS(status), 0)
        << "1: first append failed, 2: no ENOSPC, 3: append after the failure failed, "
           "4: wrong messages after reopen, 5: damage after reopen, 6: threw";
}

TEST(OutboxStoreFaults, AFailedCompactionLeavesNoTempFileAndIsNotRetriedOnEveryAck) {
    TempDir dir;
    Faults faults;
    OutboxStore store(dir.path(), 2, faults.ops());
    for (std::uint64_t seq = 1; seq <= 4; ++seq)
        ASSERT_EQ(store.append(msg(seq)), "");
    for (std::uint64_t seq = 1; seq <= 4; ++seq)
        ASSERT_EQ(store.remove(seq), "");
    ASSERT_TRUE(store.wants_compaction());
    faults.enospc = true;
    const std::string err = store.compact({}, 5);
    faults.enospc = false;
    EXPECT_NE(err.find("write " + (dir.path() / "outbox.journal.tmp").string()), std::string::npos)
        << err;
    EXPECT_FALSE(fs::exists(dir.path() / "outbox.journal.tmp"));
    EXPECT_FALSE(store.wants_compaction()) << "retried at once";
    ASSERT_EQ(store.append(msg(5)), "");
    ASSERT_EQ(store.remove(5), "");
    EXPECT_FALSE(store.wants_compaction());
    ASSERT_EQ(store.append(msg(6)), "");
    ASSERT_EQ(store.remove(6), "");
    EXPECT_TRUE(store.wants_compaction()) << "retried after compact_after more removals";
    EXPECT_EQ(store.compact({}, 7), "");
    EXPECT_FALSE(store.wants_compaction());
}

TEST(OutboxStoreFaults, AStartOnAFullDiskKeepsTheJournalUncompactedAndAppendsToIt) {
    TempDir dir;
    {
        OutboxStore store(dir.path());
        ASSERT_EQ(store.append(msg(1), "RGB", 1000), "");
        ASSERT_EQ(store.append(msg(2), "RGB", 1001), "");
    }
    Faults faults;
    faults.enospc = true;  // the compaction at open cannot be written
    std::unique_ptr<OutboxStore> store;
    ASSERT_NO_THROW(store = std::make_unique<OutboxStore>(dir.path(), 1024, faults.ops()));
    EXPECT_NE(store->startup_error().find("No space left on device"), std::string::npos)
        << store->startup_error();
    EXPECT_NE(store->startup_error().find("kept uncompacted"), std::string::npos);
    EXPECT_EQ(seqs(store->recovered().messages), (std::vector<std::uint64_t>{1, 2}));
    EXPECT_FALSE(fs::exists(dir.path() / "outbox.journal.tmp"));
    EXPECT_NE(store->append(msg(3)), "") << "the disk is still full";
    faults.enospc = false;  // space is back: the old journal is appended to
    ASSERT_EQ(store->append(msg(4), "RGB", 1002), "");
    store.reset();
    OutboxStore again(dir.path());
    EXPECT_TRUE(again.startup_error().empty()) << again.startup_error();
    EXPECT_EQ(seqs(again.recovered().messages), (std::vector<std::uint64_t>{1, 2, 4}));
    EXPECT_EQ(again.announced().at("RGB"), 1002);
    EXPECT_EQ(again.recovered().damaged_stretches, 0u);
}

TEST(OutboxStoreFaults, PerCameraWatermarksSurviveCompactionAndAReopen) {
    TempDir dir;
    {
        OutboxStore store(dir.path());
        ASSERT_EQ(store.append(msg(1), "RGB", 1000), "");
        ASSERT_EQ(store.append(msg(2), "RGB", 990), "");  // out of order: the newest stays
        ASSERT_EQ(store.append(msg(3), "NIR", 2000), "");
        ASSERT_EQ(store.note_announced("ACR", 0), "");
        ASSERT_EQ(store.compact({}, 4), "");
        ASSERT_EQ(store.append(msg(4), "NIR", 2500), "");
    }
    OutboxStore again(dir.path());
    EXPECT_EQ(again.announced(),
              (std::map<std::string, UnixMs>{{"ACR", 0}, {"NIR", 2500}, {"RGB", 1000}}));
    EXPECT_EQ(seqs(again.recovered().messages), std::vector<std::uint64_t>{4});
}

TEST(OutboxStoreFaults, AJournalWrittenBeforeTheBoostCrcOpensWithEveryMessage) {
    TempDir dir;
    fs::copy_file(fs::path(FG_SOURCE_DIR) / "tests/data/outbox_journal_before_boost_crc.journal",
                  dir.path() / "outbox.journal");
    { OutboxStore first(dir.path()); }  // reads the old file and rewrites it
    OutboxStore store(dir.path());
    EXPECT_EQ(seqs(store.recovered().messages), (std::vector<std::uint64_t>{1, 3, 4, 5}));
    EXPECT_EQ(store.recovered().next_seq, 6u);
    EXPECT_EQ(store.recovered().damaged_stretches, 0u);
}

}  // namespace
}  // namespace fg
