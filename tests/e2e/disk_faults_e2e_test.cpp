// Black-box: the storage root's filesystem going bad while the real
// `firegimbal --sim` runs (issue 11, fault injection), with a real mosquitto,
// in a private mount namespace (root; like storage_e2e_test):
//
// - remounted read-only by the kernel after an error (an ext4 image, loop-
//   mounted with errors=remount-ro; tests/support/loop_ext4.hpp says why not
//   `mount -o remount,ro`): the failed write is counted and named (EROFS),
//   capture is held (`capture_held: "storage read-only"`) while MQTT and Status
//   go on, and resumes by itself once a repaired filesystem is mounted there
//   (the journal is written onto it again);
// - the image root deleted (`rm -rf`, on a tmpfs): the daemon recreates it, writes its
//   outbox journal there again (the open one was deleted with it) and takes
//   its instance lock again, so a CamEvent saved after the deletion survives a
//   restart and a second daemon is still refused.
//
// After each, every image on disk decodes (djxl) and has its CamEvent.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <memory>

#include "tests/support/loop_ext4.hpp"
#include "tests/support/private_tmpfs.hpp"
#include "tests/support/saved_images.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

const auto* const kMountNs = ::testing::AddGlobalTestEnvironment(new MountNamespaceEnvironment);

constexpr std::uint64_t kMiB = 1024 * 1024;

class DiskFaults : public TowerTest {
  protected:
    DiskFaults() : TowerTest(Options{.dir_prefix = "fg-e2e-diskf"}) {}
    void SetUp() override {
        TowerTest::SetUp();
        station_.connect(broker_.uri());
        station_.subscribe(topic("CamEvent"));
        // The root one level below the mount point, so `rm -rf` can take the root itself.
        tower_.config().set("storage", "root", root().string());
    }
    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }
    fs::path root() const { return dir_.path() / "disk" / "images"; }
    std::size_t saved() const { return saved_images(root()).size(); }

    // `seen`: a probe that was subscribed whenever the images on disk were announced.
    void expect_everything_saved_is_intact_and_announced(const MqttProbe& seen) {
        const Strings files = saved_images(root());
        ASSERT_FALSE(files.empty()) << tower_.log();
        EXPECT_TRUE(wait_until([&] { return unannounced(files, events(seen)).empty(); }, 30s))
            << "no CamEvent for " << unannounced(files, events(seen)).front() << " ("
            << events(seen).size() << " CamEvents)\n"
            << tower_.log();
        EXPECT_EQ(undecodable(root(), files, dir_.path()), Strings{});
        EXPECT_EQ(stray_files(root()), Strings{});
    }

    MqttProbe station_;  // never cleared (fresh_status() clears probe_): every CamEvent
    // Unmounted before the base class removes the folder.
    std::unique_ptr<Tmpfs> tmpfs_;
    std::unique_ptr<LoopExt4> ext4_;
};

TEST_F(DiskFaults, AReadOnlyRemountHoldsCaptureSaysWhyKeepsStatusGoingAndResumesWhenWritable) {
    ext4_ = std::make_unique<LoopExt4>(dir_.path() / "disk.img", dir_.path() / "disk", 64 * kMiB);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_)) << tower_.log();
    ASSERT_TRUE(wait_until([&] { return saved() >= 2; }, 30s)) << tower_.log();

    ext4_->fail();
    const auto held = wait_status(
        probe_,
        [](const Json& s) {
            return s.value("capture_held", Json()) == "storage read-only" &&
                   s["counters"].value("frames_failed", 0) >= 1;
        },
        30s);
    ASSERT_TRUE(held) << tower_.log();
    EXPECT_NE(held->at("last_error").get<std::string>().find("Read-only file system"),
              std::string::npos)
        << *held;
    // Held, not failing frame after frame (the frames of the cycle under way when it
    // went read-only fail too); Status keeps coming.
    const Json first = fresh_status();
    const double since = first.value("uptime_s", 0.0);
    const auto later =
        wait_status(probe_, [&](const Json& s) { return s.value("uptime_s", 0.0) >= since + 3; });
    ASSERT_TRUE(later) << "Status stopped while read-only\n" << tower_.log();
    EXPECT_EQ(later->value("capture_held", Json()), "storage read-only") << *later;
    EXPECT_EQ(later->at("counters").at("frames_failed"), first["counters"]["frames_failed"])
        << "frames kept failing while held";
    EXPECT_TRUE(tower_.process().running());

    const std::size_t announced = events(station_).size();
    ext4_->repair_and_remount();
    EXPECT_TRUE(wait_until([&] { return events(station_).size() > announced; }, 30s))
        << "capture did not resume once writable\n"
        << tower_.log();
    EXPECT_TRUE(tower_.log_shows("capture resumes")) << tower_.log();
    tower_.stop();
    expect_everything_saved_is_intact_and_announced(station_);
}

TEST_F(DiskFaults, ADeletedRootIsRecreatedWithItsJournalAndLockAndNothingSavedAfterIsLost) {
    tmpfs_ = std::make_unique<Tmpfs>(dir_.path() / "disk", 64 * kMiB);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_)) << tower_.log();
    ASSERT_TRUE(wait_until([&] { return saved() >= 2; }, 30s)) << tower_.log();

    broker_.kill();  // so what is saved after the deletion waits in the journal
    fs::remove_all(root());
    ASSERT_TRUE(tower_.log_shows("was deleted or replaced while running")) << tower_.log();
    ASSERT_TRUE(wait_until([&] { return saved() >= 2; }, 30s)) << "no image after the deletion\n"
                                                               << tower_.log();
    // The log line comes first and the journal and lock follow it: wait for them (a CI
    // run looked in between, with the images of the cycles before the line already there).
    EXPECT_TRUE(wait_until([&] { return fs::exists(root() / ".outbox" / "outbox.journal"); }, 10s))
        << tower_.log();
    EXPECT_TRUE(wait_until([&] { return fs::exists(root() / ".firegimbal.lock"); }, 10s))
        << tower_.log();

    // The lock taken again: a second daemon on the same root is still refused.
    TowerUnderTest second(dir_.path() / "second");
    fs::create_directories(dir_.path() / "second");
    second.config() = tower_.config();
    auto& p = second.start();
    EXPECT_EQ(p.wait_exit(20s), 75) << second.log();

    // A restart (SIGKILL: no last flush) reads every undelivered CamEvent back.
    ASSERT_TRUE(wait_until([&] { return saved() >= 4; }, 30s)) << tower_.log();
    tower_.process().signal(SIGKILL);
    ASSERT_TRUE(tower_.process().wait_exit(10s));
    const Strings after_deletion = saved_images(root());
    broker_.start();
    connect_probe();
    tower_.start();
    for (const auto& f : after_deletion)
        EXPECT_TRUE(wait_event(probe_, [&](const Json& e) { return e.at("file") == f; }))
            << "no CamEvent for " << f << " after the restart\n"
            << tower_.log();
    tower_.stop();
    // Only images saved after the deletion are left; the restarted broker's
    // subscriber saw every one of them.
    expect_everything_saved_is_intact_and_announced(probe_);
}

}  // namespace
}  // namespace fg::test
