// StorageRetention (io/storage_retention.hpp) on real files in a temporary
// folder: the index from the start-up scan, room made before a write by
// deleting the oldest, undelivered images kept longest, the sweep on the
// retention thread, and the counters and gauges Status shows. The policy's
// corners are unit tests (tests/unit/retention_policy_test.cpp).

#include "io/storage_retention.hpp"

#include <gtest/gtest.h>

#include <condition_variable>
#include <filesystem>
#include <mutex>

#include "io/instance_lock.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::TempDir;
using test::write_file;

constexpr std::uint64_t kKb = 1000;

class StorageRetentionTest : public ::testing::Test {
  protected:
    void image(const std::string& camera, UnixMs ms, std::size_t bytes) {
        fs::create_directories(dir_.path() / camera);
        write_file(dir_.path() / camera / (std::to_string(ms) + ".jxl"), std::string(bytes, 'j'));
    }
    bool exists(const std::string& camera, UnixMs ms) const {
        return fs::exists(dir_.path() / camera / (std::to_string(ms) + ".jxl"));
    }
    std::unique_ptr<StorageRetention> open(RetentionLimits limits) {
        return std::make_unique<StorageRetention>(
            dir_.path(), limits, scan_camera_folders(dir_.path()),
            StorageRetention::Handlers{[this](const std::string& e) { errors_.push_back(e); },
                                       [this](const StorageStats& s) {
                                           std::lock_guard lock(mu_);
                                           swept_ = s;
                                           cv_.notify_all();
                                       }});
    }
    std::optional<StorageStats> wait_swept() {
        std::unique_lock lock(mu_);
        cv_.wait_for(lock, 10s, [this] { return swept_.has_value(); });
        return std::exchange(swept_, std::nullopt);
    }

    TempDir dir_;
    std::vector<std::string> errors_;
    std::mutex mu_;
    std::condition_variable cv_;
    std::optional<StorageStats> swept_;
};

TEST_F(StorageRetentionTest, TheStartUpScanIsIndexedAndOnlyImagesCount) {
    image("RGB", 1000, 10 * kKb);
    image("NIR", 1001, 5 * kKb);
    write_file(dir_.path() / "RGB" / "notes.txt", "not an image");
    auto r = open({});
    const StorageStats s = r->stats();
    EXPECT_EQ(s.files, 2u);
    EXPECT_EQ(s.used_bytes, 15 * kKb);
    EXPECT_EQ(s.images_deleted, 0u);
}

TEST_F(StorageRetentionTest, BeforeAWriteTheOldestImagesAcrossCamerasAreDeletedToMakeRoom) {
    image("RGB", 1000, 10 * kKb);
    image("NIR", 1001, 10 * kKb);
    image("RGB", 1002, 10 * kKb);
    image("NIR", 1003, 10 * kKb);
    auto r = open({40 * kKb, 0, 0});
    r->make_room(15 * kKb);  // 55 kB wanted, 40 allowed: the two oldest go
    EXPECT_FALSE(exists("RGB", 1000));
    EXPECT_FALSE(exists("NIR", 1001));
    EXPECT_TRUE(exists("RGB", 1002));
    EXPECT_TRUE(exists("NIR", 1003));
    image("RGB", 1004, 15 * kKb);
    r->saved("RGB", 1004, 15 * kKb);
    const StorageStats s = r->stats();
    EXPECT_EQ(s.images_deleted, 2u);
    EXPECT_EQ(s.bytes_deleted, 20 * kKb);
    EXPECT_EQ(s.undelivered_deleted, 0u);
    EXPECT_EQ(s.files, 3u);
    EXPECT_EQ(s.used_bytes, 35 * kKb);
    ASSERT_TRUE(s.free_bytes.has_value()) << "statvfs of the root";
    EXPECT_TRUE(errors_.empty()) << errors_.front();
}

TEST_F(StorageRetentionTest, AnImageWhoseCamEventIsInTheOutboxGoesOnlyWhenNothingElseIsLeft) {
    image("RGB", 1000, 10 * kKb);
    image("RGB", 1001, 10 * kKb);
    image("RGB", 1002, 10 * kKb);
    auto r = open({20 * kKb, 0, 0});
    r->set_undelivered("RGB/1000.jxl", true);
    r->make_room(0);  // 30 kB, 20 allowed: 1001 goes, though 1000 is older
    EXPECT_TRUE(exists("RGB", 1000));
    EXPECT_FALSE(exists("RGB", 1001));
    r->make_room(10 * kKb);  // only the undelivered one is left besides the newest
    EXPECT_FALSE(exists("RGB", 1000));
    EXPECT_TRUE(exists("RGB", 1002));
    EXPECT_EQ(r->stats().undelivered_deleted, 1u);
}

TEST_F(StorageRetentionTest, ReservedWritesCountSoTwoWorkersCannotBothUseTheSameRoom) {
    image("RGB", 1000, 10 * kKb);
    image("RGB", 1001, 10 * kKb);
    image("RGB", 1002, 10 * kKb);
    auto r = open({40 * kKb, 0, 0});
    r->make_room(10 * kKb);  // fits: 40 of 40
    EXPECT_TRUE(exists("RGB", 1000));
    r->make_room(10 * kKb);  // the first write is not done yet: room is made for both
    EXPECT_FALSE(exists("RGB", 1000));
    r->abandoned(10 * kKb);
    r->abandoned(10 * kKb);
    r->make_room(10 * kKb);  // 20 + 10 of 40 once both are gone
    EXPECT_TRUE(exists("RGB", 1001));
}

TEST_F(StorageRetentionTest, ASweepOnTheRetentionThreadDeletesByAgeAndReportsTheGauges) {
    image("RGB", 1000, kKb);  // 1970: older than any age limit
    image("RGB", 1001, kKb);
    image("NIR", 1002, kKb);  // NIR's newest: kept however old
    auto r = open({0, 0, 24LL * 3600 * 1000});
    r->request_sweep();
    const auto s = wait_swept();
    ASSERT_TRUE(s) << "no sweep reported";
    EXPECT_FALSE(exists("RGB", 1000));
    EXPECT_TRUE(exists("RGB", 1001));
    EXPECT_TRUE(exists("NIR", 1002));
    EXPECT_EQ(s->images_deleted, 1u);
    EXPECT_EQ(s->files, 2u);
    EXPECT_TRUE(s->free_bytes.has_value());
}

// A SIGHUP reload hands new limits over (Daemon::apply_live): enforced at once.
TEST_F(StorageRetentionTest, NewLimitsFromAReloadAreEnforcedAtOnceBySweep) {
    image("RGB", 1000, kKb);
    image("RGB", 1001, kKb);
    auto r = open({0, 0, 0});
    r->request_sweep();
    ASSERT_TRUE(wait_swept());
    EXPECT_TRUE(exists("RGB", 1000)) << "no limits yet";
    r->set_limits({0, 0, 24LL * 3600 * 1000});
    const auto s = wait_swept();
    ASSERT_TRUE(s) << "set_limits did not sweep";
    EXPECT_FALSE(exists("RGB", 1000));
    EXPECT_TRUE(exists("RGB", 1001)) << "the camera's newest stays";
    EXPECT_EQ(s->images_deleted, 1u);
}

TEST_F(StorageRetentionTest, AnImageDeletedByHandIsDroppedFromTheIndexWithoutAnError) {
    image("RGB", 1000, 10 * kKb);
    image("RGB", 1001, 10 * kKb);
    auto r = open({10 * kKb, 0, 0});
    fs::remove(dir_.path() / "RGB" / "1000.jxl");
    r->make_room(0);
    EXPECT_EQ(r->stats().files, 1u);
    EXPECT_EQ(r->stats().images_deleted, 0u) << "not retention's deletion";
    EXPECT_TRUE(errors_.empty()) << errors_.front();
}

TEST(InstanceLockTest, ASecondLockOnTheFolderIsRefusedNamingTheFileAndThePidThatHoldsIt) {
    TempDir dir;
    auto first = std::make_unique<InstanceLock>(dir.path());
    const std::string file = (dir.path() / ".firegimbal.lock").string();
    EXPECT_EQ(std::stol(test::read_file(file)), static_cast<long>(::getpid()));
    try {
        InstanceLock second(dir.path());
        FAIL() << "a second lock was granted";
    } catch (const InstanceBusy& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file), std::string::npos) << what;
        EXPECT_NE(what.find("pid " + std::to_string(::getpid())), std::string::npos) << what;
    }
    EXPECT_EQ(flock_holder(file), ::getpid());
    first.reset();
    EXPECT_NO_THROW(InstanceLock again(dir.path())) << "released with its holder";
}

TEST(InstanceLockTest, AFolderThatCannotHoldALockFileIsAnErrorNotABusyLock) {
    TempDir dir;
    write_file(dir.path() / "file", "");
    EXPECT_THROW(InstanceLock(dir.path() / "file"), std::runtime_error);
    try {
        InstanceLock lock(dir.path() / "file");
    } catch (const InstanceBusy&) {
        FAIL() << "reported as busy";
    } catch (const std::runtime_error&) {
    }
}

}  // namespace
}  // namespace fg
