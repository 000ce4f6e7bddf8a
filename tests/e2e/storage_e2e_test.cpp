// Black-box: storage retention and a full disk (issue 10 item 1) on the real
// `firegimbal --sim` against a real mosquitto, with the storage root on a small
// tmpfs in a private mount namespace (tests/support/private_tmpfs.hpp; root).
//
// Retention: with [storage] max_total_mb small and back-to-back cycles, the
// images under the root stay within the limit plus one cycle while the root
// turns over several times; the oldest go first, each camera's newest stays,
// and every deleted image had been announced (a station collects CamEvents).
//
// Full disk: a tmpfs a few MB larger than one cycle and no retention. The
// daemon keeps running and publishing Status with the error, counts the failed
// frames, holds capture, leaves no temp or partial file; deleting images by
// hand lets capture resume by itself; a restart on the full filesystem comes up
// and publishes Status.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <vector>

#include "tests/support/private_tmpfs.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const auto* const kMountNs = ::testing::AddGlobalTestEnvironment(new MountNamespaceEnvironment);

constexpr std::uint64_t kMiB = 1024 * 1024;

struct OnDisk {
    std::map<std::string, std::uint64_t> images;  // "RGB/123.jxl" -> bytes
    std::vector<std::string> others;              // anything else in the camera folders
    std::uint64_t bytes = 0;
};

OnDisk on_disk(const fs::path& root) {
    OnDisk d;
    for (const auto& cam : fs::directory_iterator(root)) {
        const std::string name = cam.path().filename().string();
        if (!cam.is_directory() || name.starts_with(".")) continue;
        for (const auto& f : fs::directory_iterator(cam.path())) {
            const std::string file = name + "/" + f.path().filename().string();
            if (f.path().extension() == ".jxl" && !f.path().filename().string().starts_with(".")) {
                // The daemon's retention may delete it between the listing and here: then
                // it takes no space any more and is not counted.
                std::error_code gone;
                const std::uint64_t size = fs::file_size(f.path(), gone);
                if (gone) continue;
                d.images[file] = size;
                d.bytes += size;
            } else {
                d.others.push_back(file);
            }
        }
    }
    return d;
}

long long stamp(const std::string& file) {
    return std::stoll(fs::path(file).stem().string());
}

/// The files the daemon's debug log says retention deleted, in order.
std::vector<std::string> deleted_in_log(const std::string& log) {
    static const std::regex line(R"(retention: deleted ([A-Za-z0-9_-]+/[0-9]+\.jxl) \()");
    std::vector<std::string> v;
    for (std::sregex_iterator it(log.begin(), log.end(), line), end; it != end; ++it)
        v.push_back((*it)[1].str());
    return v;
}

class StorageE2E : public TowerTest {
  protected:
    void SetUp() override {
        TowerTest::SetUp();
        station_.connect(broker_.uri());
        station_.subscribe(topic("CamEvent"));
        // Frames of a few hundred KB, so a few cycles fill a few MB.
        tower_.config().cameras({"RGB", "NIR"}, 480, 360);
    }
    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }
    void mount(std::uint64_t bytes) { tmpfs_ = std::make_unique<Tmpfs>(tower_.storage(), bytes); }

    /// CamEvents the station received: file -> event.
    std::map<std::string, Json> announced() const {
        std::map<std::string, Json> m;
        for (const auto& e : events(station_))
            m[e.at("file").get<std::string>()] = e;
        return m;
    }
    /// The biggest cycle so far: per camera its largest image, summed.
    std::uint64_t largest_cycle() const {
        std::map<std::string, std::uint64_t> per_camera;
        for (const auto& e : events(station_)) {
            auto& b = per_camera[e.at("camera").get<std::string>()];
            b = std::max(b, e.at("bytes").get<std::uint64_t>());
        }
        std::uint64_t sum = 0;
        for (const auto& [cam, b] : per_camera)
            sum += b;
        return sum;
    }

    MqttProbe station_;             // never cleared: every CamEvent of the run
    std::unique_ptr<Tmpfs> tmpfs_;  // unmounted before the base class removes the folder
};

TEST_F(StorageE2E, UsageStaysWithinMaxTotalPlusOneCycleOldestGoFirstAndOnlyAnnouncedImagesGo) {
    mount(64 * kMiB);
    constexpr std::uint64_t kLimit = 3 * kMiB;
    tower_.config().set("storage", "max_total_mb", 3LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_)) << tower_.log();

    // Instead of a minute of wall time: until the root has turned over several times.
    constexpr std::uint64_t kDeletions = 40;
    std::uint64_t deleted = 0, worst = 0;
    Json last;
    for (int i = 0; i < 120 && deleted < kDeletions; ++i) {
        const Json s = fresh_status();
        ASSERT_TRUE(s.contains("counters")) << tower_.log();
        deleted = s["counters"].value("images_deleted", 0ULL);
        worst = std::max(worst, on_disk(tower_.storage()).bytes);
        ASSERT_LE(worst, kLimit + largest_cycle()) << "over the limit plus one cycle";
        last = s;
    }
    ASSERT_GE(deleted, kDeletions) << tower_.log();
    EXPECT_EQ(last["counters"]["undelivered_deleted"], 0) << last;
    EXPECT_GT(last["counters"]["bytes_deleted"].get<std::uint64_t>(), 0u) << last;
    EXPECT_LE(last["storage"]["used_mb"].get<double>() * kMiB, double(kLimit + largest_cycle()))
        << last;
    EXPECT_GT(last["storage"]["files"].get<std::size_t>(), 0u) << last;
    EXPECT_TRUE(last["storage"]["free_mb"].is_number()) << last;
    tower_.stop();  // every CamEvent delivered and every deletion logged

    const OnDisk disk = on_disk(tower_.storage());
    const auto events = announced();
    const auto gone = deleted_in_log(tower_.log());
    ASSERT_GE(gone.size(), kDeletions);
    EXPECT_LE(disk.bytes, kLimit + largest_cycle());
    EXPECT_TRUE(disk.others.empty()) << disk.others.front();
    long long newest_gone = 0;
    for (const auto& file : gone) {
        EXPECT_EQ(events.count(file), 1u) << file << " was deleted but never announced";
        EXPECT_EQ(disk.images.count(file), 0u) << file << " is logged as deleted but is there";
        newest_gone = std::max(newest_gone, stamp(file));
    }
    // Every image is either still there or deleted by retention, never lost otherwise.
    EXPECT_EQ(disk.images.size() + gone.size(), events.size());
    std::map<std::string, std::string> newest_of;  // camera -> newest announced file
    for (const auto& [file, e] : events) {
        auto& n = newest_of[e.at("camera").get<std::string>()];
        if (n.empty() || stamp(file) > stamp(n)) n = file;
    }
    for (const auto& [camera, file] : newest_of)
        EXPECT_EQ(disk.images.count(file), 1u) << camera << "'s newest image " << file << " went";
    for (const auto& [file, bytes] : disk.images)
        EXPECT_GE(stamp(file), newest_gone) << file << " stayed while a newer image went";
}

/// Fills the filesystem of `folder` with one file until the next write fails.
void fill_up(const fs::path& folder) {
    const fs::path filler = folder / "filler";
    const int fd = ::open(filler.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ASSERT_GE(fd, 0);
    std::vector<char> chunk(4096, 'x');
    while (::write(fd, chunk.data(), chunk.size()) > 0) {
    }
    EXPECT_EQ(errno, ENOSPC);
    ::close(fd);
}

TEST_F(StorageE2E, AFullDiskHoldsCaptureKeepsStatusGoingLeavesNoPartialFileAndResumesWhenFreed) {
    // One cycle is under 1 MiB here: the disk fills within a few cycles.
    mount(4 * kMiB);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_)) << tower_.log();
    const auto full = wait_status(
        probe_,
        [](const Json& s) {
            return s.value("capture_held", Json()) == "disk full" &&
                   s["counters"].value("frames_failed", 0) >= 1;
        },
        60s);
    ASSERT_TRUE(full) << tower_.log();
    EXPECT_NE(full->at("last_error").get<std::string>().find("No space left on device"),
              std::string::npos)
        << *full;
    EXPECT_GE(full->at("counters").at("frames_failed").get<int>(), 1) << *full;
    // Still alive and still reporting, capture still held.
    const Json later = fresh_status();
    EXPECT_GT(later.value("uptime_s", 0.0), full->value("uptime_s", 0.0));
    EXPECT_EQ(later.value("capture_held", Json()), "disk full") << later;
    EXPECT_TRUE(tower_.process().running());

    // Every image on disk is complete (the size its CamEvent announced); no temp file.
    ASSERT_TRUE(wait_until([&] { return on_disk(tower_.storage()).others.empty(); }, 10s))
        << "a temp or partial file stayed: " << on_disk(tower_.storage()).others.front();
    const auto events = announced();
    const OnDisk disk = on_disk(tower_.storage());
    ASSERT_FALSE(disk.images.empty());
    for (const auto& [file, bytes] : disk.images) {
        ASSERT_EQ(events.count(file), 1u) << file << " on disk but never announced";
        EXPECT_EQ(events.at(file).at("bytes").get<std::uint64_t>(), bytes) << file;
    }
    EXPECT_FALSE(fs::exists(tower_.storage() / ".outbox" / "outbox.journal.tmp"));

    // An operator frees space: capture resumes by itself.
    for (const auto& [file, bytes] : disk.images)
        fs::remove(tower_.storage() / file);
    station_.clear();
    EXPECT_TRUE(wait_event(
        station_, [](const Json&) { return true; }, 30s))
        << "capture did not resume after space was freed\n"
        << tower_.log();
    EXPECT_TRUE(tower_.log_shows("capture resumes")) << tower_.log();
    tower_.stop();

    // A restart on a filesystem with no room left at all comes up and reports.
    fill_up(tower_.storage());
    probe_.clear();
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 30s)) << tower_.log();
    const auto status = wait_status(
        probe_, [](const Json&) { return true; }, 20s);
    ASSERT_TRUE(status) << tower_.log();
    EXPECT_TRUE(tower_.process().running());
    EXPECT_TRUE(tower_.log_shows("kept uncompacted", 1, 5s)) << tower_.log();
}

}  // namespace
}  // namespace fg::test
