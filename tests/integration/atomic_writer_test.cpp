// write_file_atomically on a real filesystem: complete file after rename, no temp left, no
// overwrite, errno text on failures (ENOTDIR, EFBIG, ENOSPC on a tiny tmpfs), stale temp cleanup
// limited to the writer's own temp pattern in camera folders.

#include "io/atomic_writer.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> pattern(std::size_t n) {
    std::vector<std::uint8_t> v(n);
    for (std::size_t i = 0; i < n; ++i)
        v[i] = static_cast<std::uint8_t>((i * 31) ^ (i >> 8));
    return v;
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string content(const fs::path& p) {
    return test::read_file(p);
}

class AtomicWriterTest : public ::testing::Test {
  protected:
    test::TempDir dir_{"fg-atomic-test"};
    fs::path root() const { return dir_.path(); }
};

TEST_F(AtomicWriterTest, WritesTheCompleteFileAndLeavesNoTemp) {
    const auto bytes = pattern(300000);
    const fs::path final_path = root() / "RGB" / "1765572000123.jxl";
    const WriteOutcome out = write_file_atomically(final_path, bytes);
    ASSERT_TRUE(out.ok()) << out.error;
    EXPECT_TRUE(out.error.empty());
    EXPECT_EQ(content(final_path), std::string(bytes.begin(), bytes.end()));
    EXPECT_EQ(names_in(root() / "RGB"), std::vector<std::string>{"1765572000123.jxl"});
    // Readable by a ground-station user, not just by the daemon's.
    const auto perms = fs::status(final_path).permissions();
    EXPECT_NE(perms & fs::perms::others_read, fs::perms::none);
}

TEST_F(AtomicWriterTest, CreatesMissingFolders) {
    const fs::path final_path = root() / "a" / "b" / "NIR" / "5.jxl";
    ASSERT_TRUE(write_file_atomically(final_path, pattern(10)).ok());
    EXPECT_EQ(fs::file_size(final_path), 10u);
}

TEST_F(AtomicWriterTest, WritesAnEmptyFile) {
    const fs::path final_path = root() / "empty.jxl";
    ASSERT_TRUE(write_file_atomically(final_path, {}).ok());
    EXPECT_EQ(fs::file_size(final_path), 0u);
}

TEST_F(AtomicWriterTest, NeverOverwritesAnExistingFile) {
    const fs::path final_path = root() / "RGB" / "7.jxl";
    fs::create_directories(final_path.parent_path());
    test::write_file(final_path, "original");
    ASSERT_TRUE(fs::exists(final_path));
    const WriteOutcome out = write_file_atomically(final_path, pattern(1000));
    EXPECT_EQ(out.status, WriteStatus::Exists);
    EXPECT_NE(out.error.find(final_path.string()), std::string::npos) << out.error;
    EXPECT_EQ(content(final_path), "original");
    EXPECT_EQ(names_in(root() / "RGB"), std::vector<std::string>{"7.jxl"});
}

TEST_F(AtomicWriterTest, FolderThatIsAFileReportsPathAndErrnoText) {
    test::write_file(root() / "RGB", "a file where the camera folder should be");
    ASSERT_TRUE(fs::is_regular_file(root() / "RGB"));
    const WriteOutcome out = write_file_atomically(root() / "RGB" / "1.jxl", pattern(10));
    EXPECT_EQ(out.status, WriteStatus::Failed);
    EXPECT_NE(out.error.find((root() / "RGB").string()), std::string::npos) << out.error;
    EXPECT_TRUE(out.error.find("Not a directory") != std::string::npos ||
                out.error.find("File exists") != std::string::npos)
        << out.error;
}

TEST_F(AtomicWriterTest, ReadOnlyFolderReportsPermissionDenied) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
    fs::create_directories(root() / "RGB");
    fs::permissions(root() / "RGB", fs::perms::owner_read | fs::perms::owner_exec);
    const WriteOutcome out = write_file_atomically(root() / "RGB" / "1.jxl", pattern(10));
    fs::permissions(root() / "RGB", fs::perms::owner_all);
    EXPECT_EQ(out.status, WriteStatus::Failed);
    EXPECT_NE(out.error.find("Permission denied"), std::string::npos) << out.error;
}

TEST_F(AtomicWriterTest, FailedWriteRemovesTheTempFileAndNamesIt) {
    // A file size limit makes write() fail part-way (EFBIG), like a disk filling up mid-file.
    struct rlimit old_limit {};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old_limit;
    small.rlim_cur = 4096;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const WriteOutcome out = write_file_atomically(root() / "RGB" / "9.jxl", pattern(65536));
    ::setrlimit(RLIMIT_FSIZE, &old_limit);
    ::signal(SIGXFSZ, old_handler);

    EXPECT_EQ(out.status, WriteStatus::Failed);
    EXPECT_NE(out.error.find("File too large"), std::string::npos) << out.error;
    EXPECT_NE(out.error.find((root() / "RGB" / ".9.jxl.").string()), std::string::npos)
        << "the error names the hidden temp file: " << out.error;
    EXPECT_TRUE(names_in(root() / "RGB").empty()) << "temp file left behind";
}

/// Runs in a child with its own mount namespace, so the tiny tmpfs is private to it.
/// Exit codes: 0 pass, 77 cannot mount (no CAP_SYS_ADMIN), others a failed expectation.
int disk_full_child(const fs::path& mnt) {
    if (::unshare(CLONE_NEWNS) != 0) return 77;
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) return 77;
    if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0) return 77;
    const WriteOutcome out = write_file_atomically(mnt / "RGB" / "1.jxl", pattern(512 * 1024));
    int rc = 0;
    if (out.status != WriteStatus::Failed)
        rc = 1;
    else if (out.error.find("No space left on device") == std::string::npos)
        rc = 2;
    else if (!fs::is_empty(mnt / "RGB"))
        rc = 3;
    else if (fs::exists(mnt / "RGB" / "1.jxl"))
        rc = 4;
    ::umount(mnt.c_str());
    return rc;
}

TEST_F(AtomicWriterTest, DiskFullIsReportedAsNoSpaceLeftAndCleansUp) {
    const fs::path mnt = root() / "mnt";
    fs::create_directories(mnt);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) ::_exit(disk_full_child(mnt));
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
    EXPECT_EQ(WEXITSTATUS(status), 0)
        << "1: not Failed, 2: no ENOSPC text, 3: temp left, 4: final file exists";
}

TEST_F(AtomicWriterTest, RemovesOnlyTheImageWritersTempFilesInCameraFolders) {
    fs::create_directories(root() / "RGB");
    test::write_file(root() / "RGB" / ".1765572000123.jxl.XyZ123.tmp", "stale");
    test::write_file(root() / "RGB" / "1765572000123.jxl", "keep");
    test::write_file(root() / "RGB" / "notes.tmp", "keep: not hidden");
    test::write_file(root() / "RGB" / ".hidden", "keep: not .tmp");
    test::write_file(root() / "RGB" / ".editor-swap.tmp", "keep: not the writer's pattern");
    fs::create_directories(root() / "RGB" / "deeper");
    test::write_file(root() / "RGB" / "deeper" / ".2.jxl.Ab12Cd.tmp", "keep: not our layout");
    test::write_file(root() / ".1.jxl.Ab12Cd.tmp", "keep: the root is no camera folder");
    fs::create_directories(root() / ".outbox");
    test::write_file(root() / ".outbox" / ".3.jxl.Ab12Cd.tmp", "keep: hidden folder");

    EXPECT_EQ(remove_stale_temp_files(root()), 1u);
    EXPECT_EQ(names_in(root() / "RGB"),
              (std::vector<std::string>{".editor-swap.tmp", ".hidden", "1765572000123.jxl",
                                        "deeper", "notes.tmp"}));
    EXPECT_TRUE(fs::exists(root() / "RGB" / "deeper" / ".2.jxl.Ab12Cd.tmp"));
    EXPECT_TRUE(fs::exists(root() / ".1.jxl.Ab12Cd.tmp"));
    EXPECT_TRUE(fs::exists(root() / ".outbox" / ".3.jxl.Ab12Cd.tmp"));
}

TEST_F(AtomicWriterTest, StaleCleanupOfAMissingFolderRemovesNothing) {
    EXPECT_EQ(remove_stale_temp_files(root() / "does-not-exist"), 0u);
}

TEST(TempFileName, MatchesOnlyTheImageWritersPattern) {
    EXPECT_TRUE(is_temp_file_name(".1.jxl.abcdef.tmp"));
    EXPECT_TRUE(is_temp_file_name(".1765572000123.jxl.A1b2C3.tmp"));
    EXPECT_FALSE(is_temp_file_name("1.jxl"));
    EXPECT_FALSE(is_temp_file_name("a.tmp"));
    EXPECT_FALSE(is_temp_file_name(".tmp"));
    EXPECT_FALSE(is_temp_file_name(".jxl"));
    EXPECT_FALSE(is_temp_file_name(".x.jxl.abcdef.tmp"));
    EXPECT_FALSE(is_temp_file_name(".1.jxl.abcde.tmp"));
    EXPECT_FALSE(is_temp_file_name(".1.png.abcdef.tmp"));
    EXPECT_FALSE(is_temp_file_name(".editor-swap.tmp"));
}

}  // namespace
}  // namespace fg
