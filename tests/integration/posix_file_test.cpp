// io/posix_file and io/unique_fd on a real filesystem, with injected fsync
// failures where a real disk cannot be made to fail on cue: a folder fsync
// that fails after the rename is a saved file plus a warning, a new camera
// folder is fsynced in the root, every step is named in its error, a
// replacing write with a fixed temp name (the journal compaction's) works
// over a stale temp, and a password file readable by others is warned about.

#include "io/posix_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cerrno>
#include <set>

#include "io/atomic_writer.hpp"
#include "io/unique_fd.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;

std::span<const std::uint8_t> bytes_of(const std::string& s) {
    return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

ino_t inode_of(const fs::path& p) {
    struct stat st {};
    EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
    return st.st_ino;
}

bool is_folder(int fd) {
    struct stat st {};
    return ::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode);
}

/// fsync that records the folders it was called on and can fail for folders or files.
struct FsyncSpy {
    std::set<ino_t> folders_synced;
    bool fail_folders = false;
    bool fail_files = false;
    FileOps ops() {
        FileOps o = FileOps::system();
        o.fsync = [this](int fd) {
            const bool folder = is_folder(fd);
            if ((folder && fail_folders) || (!folder && fail_files)) {
                errno = EIO;
                return -1;
            }
            if (folder) {
                struct stat st {};
                ::fstat(fd, &st);
                folders_synced.insert(st.st_ino);
            }
            return ::fsync(fd);
        };
        return o;
    }
};

class PosixFile : public ::testing::Test {
  protected:
    test::TempDir dir_{"fg-posix-file-test"};
    fs::path root() const { return dir_.path(); }
};

TEST_F(PosixFile, AFailedFolderFsyncAfterTheRenameIsASavedFileWithAWarning) {
    fs::create_directories(root() / "RGB");
    FsyncSpy spy;
    spy.fail_folders = true;
    const WriteOutcome out =
        write_file_atomically(root() / "RGB" / "1.jxl", bytes_of("img"), spy.ops());
    EXPECT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.error, "");
    EXPECT_EQ(out.warning, "fsync folder " + (root() / "RGB").string() + ": Input/output error");
    EXPECT_EQ(test::read_file(root() / "RGB" / "1.jxl"), "img");
}

TEST_F(PosixFile, ANewCameraFolderIsFsyncedInTheRoot) {
    FsyncSpy spy;
    const WriteOutcome out =
        write_file_atomically(root() / "NIR" / "1.jxl", bytes_of("x"), spy.ops());
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(out.warning, "");
    EXPECT_TRUE(spy.folders_synced.count(inode_of(root()))) << "root not fsynced";
    EXPECT_TRUE(spy.folders_synced.count(inode_of(root() / "NIR"))) << "camera folder not fsynced";
    spy.folders_synced.clear();
    ASSERT_TRUE(write_file_atomically(root() / "NIR" / "2.jxl", bytes_of("y"), spy.ops()).ok());
    EXPECT_FALSE(spy.folders_synced.count(inode_of(root()))) << "root fsynced with no new folder";
}

TEST_F(PosixFile, AFailedFileFsyncIsAFailedSaveNamingTheStepAndLeavesNothing) {
    FsyncSpy spy;
    spy.fail_files = true;
    const WriteOutcome out =
        write_file_atomically(root() / "RGB" / "1.jxl", bytes_of("x"), spy.ops());
    EXPECT_EQ(out.status, WriteStatus::Failed);
    EXPECT_TRUE(out.error.starts_with("fsync " + (root() / "RGB" / ".1.jxl.").string()))
        << out.error;
    EXPECT_NE(out.error.find(": Input/output error"), std::string::npos) << out.error;
    EXPECT_TRUE(fs::is_empty(root() / "RGB"));
}

TEST_F(PosixFile, AReplacingWriteWithAFixedTempNameGoesOverAStaleTempAndTheOldFile) {
    test::write_file(root() / "journal", "old");
    test::write_file(root() / "journal.tmp", "stale temp from a crash, longer than the new file");
    const WriteOutcome out =
        write_file_durably(DurableTarget{root() / "journal", true, false, 0600}, bytes_of("new"));
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_EQ(test::read_file(root() / "journal"), "new");
    EXPECT_FALSE(fs::exists(root() / "journal.tmp"));
    EXPECT_EQ(fs::status(root() / "journal").permissions() & fs::perms::all, fs::perms(0600));
}

TEST_F(PosixFile, APasswordFileReadableByOthersGetsAWarningNamingTheFix) {
    const fs::path pw = root() / "password";
    test::write_file(pw, "secret\n");
    fs::permissions(pw, fs::perms(0600));
    EXPECT_EQ(readable_by_others_warning(pw), "");
    fs::permissions(pw, fs::perms(0640));
    EXPECT_EQ(readable_by_others_warning(pw),
              pw.string() + " is readable by its group (mode 0640): make it 0600 (chmod 600 " +
                  pw.string() + ")");
    fs::permissions(pw, fs::perms(0644));
    EXPECT_NE(readable_by_others_warning(pw).find("readable by every user (mode 0644)"),
              std::string::npos);
}

TEST(UniqueFdTest, ClosesOnDestructionAndMovesOwnership) {
    int raw = -1;
    {
        UniqueFd fd(::open("/dev/null", O_RDONLY | O_CLOEXEC));
        ASSERT_TRUE(fd.valid());
        raw = fd.get();
        UniqueFd moved(std::move(fd));
        EXPECT_FALSE(fd.valid());  // NOLINT(bugprone-use-after-move): the point of the test
        EXPECT_EQ(moved.get(), raw);
        EXPECT_NE(::fcntl(raw, F_GETFD), -1) << "closed by the move";
    }
    EXPECT_EQ(::fcntl(raw, F_GETFD), -1) << "not closed on destruction";
    EXPECT_EQ(errno, EBADF);
    UniqueFd fd(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    EXPECT_EQ(fd.close(), 0);
    EXPECT_FALSE(fd.valid());
    EXPECT_EQ(fd.close(), 0) << "closing twice is harmless";
}

}  // namespace
}  // namespace fg
