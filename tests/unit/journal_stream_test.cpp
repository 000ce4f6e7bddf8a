// JOURNAL_STREAM: stderr goes to journald only when the variable names
// stderr's own device and inode.
#include "io/journal_stream.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "core/journal_stream_id.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

TEST(JournalStream, ParsesDeviceColonInode) {
    const auto id = parse_journal_stream("8:123456");
    ASSERT_TRUE(id);
    EXPECT_EQ(id->device, 8u);
    EXPECT_EQ(id->inode, 123456u);
}

TEST(JournalStream, AnythingButTwoDecimalNumbersIsNotAStream) {
    for (const char* bad : {"", ":", "8", "8:", ":9", "8:9:10", "x:9", "8:9x", "-8:9", "8:+9",
                            " 8:9", "8 :9", "99999999999999999999:1"})
        EXPECT_FALSE(parse_journal_stream(bad)) << "'" << bad << "'";
}

class JournalStreamFd : public ::testing::Test {
  protected:
    void SetUp() override {
        fd_ = ::open((dir_.path() / "stderr").c_str(), O_WRONLY | O_CREAT, 0600);
        ASSERT_GE(fd_, 0);
        struct stat st {};
        ASSERT_EQ(::fstat(fd_, &st), 0);
        dev_ = static_cast<std::uint64_t>(st.st_dev);
        ino_ = static_cast<std::uint64_t>(st.st_ino);
    }
    void TearDown() override { ::close(fd_); }

    test::TempDir dir_{"fg-journal-stream"};
    int fd_ = -1;
    std::uint64_t dev_ = 0;
    std::uint64_t ino_ = 0;
};

TEST_F(JournalStreamFd, TheDescriptorWhoseDeviceAndInodeTheVariableNamesIsTheJournal) {
    const std::string value = std::to_string(dev_) + ":" + std::to_string(ino_);
    EXPECT_TRUE(fd_is_journal_stream(fd_, value));
}

TEST_F(JournalStreamFd, AnInheritedVariableNamingAnotherStreamIsNot) {
    EXPECT_FALSE(fd_is_journal_stream(fd_, std::to_string(dev_) + ":" + std::to_string(ino_ + 1)));
    EXPECT_FALSE(fd_is_journal_stream(fd_, std::to_string(dev_ + 1) + ":" + std::to_string(ino_)));
}

TEST_F(JournalStreamFd, NoVariableOrAGarbledOneIsNot) {
    EXPECT_FALSE(fd_is_journal_stream(fd_, std::nullopt));
    EXPECT_FALSE(fd_is_journal_stream(fd_, "journal"));
}

TEST_F(JournalStreamFd, AClosedDescriptorIsNot) {
    const std::string value = std::to_string(dev_) + ":" + std::to_string(ino_);
    const int closed = ::dup(fd_);
    ::close(closed);
    EXPECT_FALSE(fd_is_journal_stream(closed, value));
}

}  // namespace
}  // namespace fg
