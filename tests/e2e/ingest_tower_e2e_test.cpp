// The real tower and the real station: `firegimbal --sim` sending its saved files
// ([delivery] mode = full, docs/delivery.md) to `firegimbal-ingest` through a real
// mosquitto; a tower in mode = none whose every announced image ingest fetches; and a
// station that missed every CamEvent, which catches up from the tower's `files` listing.
// Each archived image must be byte-identical to the file on the tower's disk.

#include <gtest/gtest.h>

#include "ingest_layout.hpp"
#include "tests/support/ingest_tower.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class IngestTowerE2E : public TowerTest {
  protected:
    IngestTowerE2E() : TowerTest(Options{.dir_prefix = "fg-e2e-ingest"}) {}

    IngestUnderTest ingest(const std::string& ingest_keys) {
        write_file(dir_.path() / "ingest.ini", "[ingest]\n" + ingest_keys);
        return IngestUnderTest({"-b", broker_.uri(), "--archive", archive().string(), "-c",
                                (dir_.path() / "ingest.ini").string(), "--client-id", "station"},
                               dir_.path() / "ingest.log");
    }
    fs::path archive() const { return dir_.path() / "archive"; }
    /// Waits for `n` CamEvents, then for each of their files in the archive, and
    /// compares it with the tower's.
    void expect_archived(std::size_t n, const IngestUnderTest& run) {
        std::size_t seen = 0;
        ASSERT_TRUE(wait_event(probe_, [&](const Json&) { return ++seen >= n; })) << tower_.log();
        for (const Json& e : events(probe_)) {
            const auto id = parse_image_id(e.at("id").get<std::string>());
            ASSERT_TRUE(id);
            const fs::path file = archive() / ingest::archive_path(*id);
            ASSERT_TRUE(wait_until([&] { return fs::exists(file); }, 20s))
                << id->text() << " not archived\n"
                << run.log() << tower_.log();
            EXPECT_EQ(read_file(file),
                      read_file(tower_.storage() / e.at("file").get<std::string>()))
                << id->text();
        }
    }
};

TEST_F(IngestTowerE2E, EveryFileATowerSendsInFullModeIsArchivedByteIdentical) {
    auto run = ingest("fetch_after_s = 30\n");
    run.start();
    tower_.config().cameras({"RGB", "NIR"}, 320, 240);
    tower_.config().set("capture", "interval_s", 0.5);
    tower_.config().set("delivery", "mode", "full").set("delivery", "chunk_kb", 4LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    expect_archived(6, run);
    tower_.stop();
    EXPECT_EQ(run.terminate(), 0);
}

TEST_F(IngestTowerE2E, ATowerInModeNoneHasEveryAnnouncedImageFetched) {
    auto run = ingest("fetch_after_s = 0.5\n");
    run.start();
    tower_.config().cameras({"RGB"}, 320, 240);
    tower_.config().set("capture", "interval_s", 1.0).set("delivery", "chunk_kb", 8LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    expect_archived(3, run);
    tower_.stop();
    EXPECT_EQ(run.terminate(), 0);
    EXPECT_NE(run.log().find("fetch 1 of 5 sent (whole file)"), std::string::npos) << run.log();
}

TEST_F(IngestTowerE2E, AStationThatMissedEveryCamEventCatchesUpFromTheTowersListing) {
    tower_.config().cameras({"RGB", "NIR"}, 320, 240);
    tower_.config().set("capture", "interval_s", 0.5).set("delivery", "chunk_kb", 8LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    ASSERT_TRUE(wait_until([&] { return saved_files(tower_.storage()).size() >= 6; }, 30s))
        << tower_.log();
    // Paused and drained: every CamEvent went to a broker no station listened on.
    ASSERT_TRUE(pause_and_drain(probe_)) << tower_.log();
    const auto saved = saved_files(tower_.storage());

    // A new client id: no session, so nothing the broker kept; the tower is known from
    // its retained Availability alone.
    auto run = ingest("fetch_after_s = 0.5\ncatch_up_interval_s = 1\ncatch_up_settle_s = 0\n");
    run.start();
    for (const std::string& f : saved) {
        const auto id = parse_image_id("T01/" + f);
        ASSERT_TRUE(id) << f;
        const fs::path file = archive() / ingest::archive_path(*id);
        ASSERT_TRUE(wait_until([&] { return fs::exists(file); }, 30s)) << f << " not archived\n"
                                                                       << run.log() << tower_.log();
        EXPECT_EQ(read_file(file), read_file(tower_.storage() / f)) << f;
    }
    EXPECT_EQ(count_of(run.log(), "the tower holds it and it never came"), saved.size())
        << run.log();
    // Caught up: the cursor moved past them, so the next listings find nothing new.
    EXPECT_TRUE(
        wait_until([&] { return fs::exists(archive() / ingest::cursor_path("T01")); }, 10s));
    tower_.stop();
    EXPECT_EQ(run.terminate(), 0);
}

}  // namespace
}  // namespace fg::test
