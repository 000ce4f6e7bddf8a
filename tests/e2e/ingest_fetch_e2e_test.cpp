// firegimbal-ingest asks towers for what is missing (docs/ingest.md "Fetching what is
// missing"): a fetch Command after fetch_after_s of quiet, for the missing chunks or the
// whole file; the fake tower (tests/support/ingest_tower) answers like a real one.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/sha256.hpp"
#include "ingest_layout.hpp"
#include "tests/support/ingest_tower.hpp"
#include "tests/support/mosquitto.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr std::uint64_t kChunk = 16 * 1024;

class IngestFetchE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        tower_.connect(broker_.uri());
    }
    IngestUnderTest ingest(const std::string& ingest_keys) {
        write_file(dir_.path() / "ingest.ini", "[ingest]\n" + ingest_keys +
                                                   "scan_interval_s = 0.1\n[metrics]\ntextfile = " +
                                                   metrics().string() + "\ninterval_s = 0.1\n");
        return IngestUnderTest({"-b", broker_.uri(), "--archive", archive().string(), "-c",
                                (dir_.path() / "ingest.ini").string(), "--client-id", "fetch-test"},
                               dir_.path() / "ingest.log");
    }
    fs::path archive() const { return dir_.path() / "archive"; }
    fs::path metrics() const { return dir_.path() / "ingest.prom"; }
    bool archived(const ImageId& id) const {
        std::error_code ec;
        return fs::exists(archive() / ingest::archive_path(id), ec);
    }
    double metric(const std::string& name) const {
        std::error_code ec;
        if (!fs::exists(metrics(), ec)) return -1;
        return metric_value(read_file(metrics()), "firegimbal_ingest_" + name);
    }

    TempDir dir_{"fg-ingest-fetch"};
    Mosquitto broker_;
    FakeTower tower_{"T01", kChunk};
};

// fetch_after_s = 1 where the tower answers: its answer must come before a second fetch
// would, also under ThreadSanitizer's slowness.
TEST_F(IngestFetchE2E, ACamEventWithNoChunksFetchesTheWholeFileAndTheAnswerIsArchived) {
    auto run = ingest("fetch_after_s = 1\n");
    run.start();
    const ImageId id = tower_.add_file("RGB", 1765572000010, 3 * kChunk + 5);
    tower_.publish(tower_.cam_event_topic(), tower_.cam_event(id));
    ASSERT_TRUE(tower_.wait_fetches(1, 10s)) << run.log();
    const Json fetch = Json::parse(tower_.fetches()[0]);
    EXPECT_EQ(fetch["cmd"], "fetch");
    EXPECT_EQ(fetch["file"], "RGB/1765572000010.jxl");
    EXPECT_FALSE(fetch.contains("chunks"));
    ASSERT_TRUE(wait_until([&] { return archived(id); }, 10s)) << run.log();
    EXPECT_EQ(read_file(archive() / ingest::archive_path(id)), tower_.bytes(id));
    ASSERT_EQ(run.terminate(), 0);
    EXPECT_EQ(metric("fetches_sent_total"), 1.0);
}

TEST_F(IngestFetchE2E, OnlyTheMissingMiddleChunkIsFetched) {
    auto run = ingest("fetch_after_s = 1\n");
    run.start();
    const ImageId id = tower_.add_file("NIR", 1765572000011, 2 * kChunk + 100);
    const auto chunks = tower_.chunks(id);
    ASSERT_EQ(chunks.size(), 3u);
    tower_.publish(tower_.cam_event_topic(), tower_.cam_event(id));
    tower_.publish(tower_.image_topic(id), chunks[0]);
    tower_.publish(tower_.image_topic(id), chunks[2]);
    ASSERT_TRUE(tower_.wait_fetches(1, 10s)) << run.log();
    const Json fetch = Json::parse(tower_.fetches()[0]);
    EXPECT_EQ(fetch["chunks"], Json::array({1}));
    ASSERT_TRUE(wait_until([&] { return archived(id); }, 10s)) << run.log();
    EXPECT_EQ(read_file(archive() / ingest::archive_path(id)), tower_.bytes(id));
    EXPECT_EQ(run.terminate(), 0);
}

TEST_F(IngestFetchE2E, AnUnansweredFileIsGivenUpAfterItsAttemptsAndMovedToFailed) {
    tower_.set_answer_fetches(false);
    auto run = ingest("fetch_after_s = 0.2\nfetch_attempts = 2\n");
    run.start();
    const ImageId id = tower_.add_file("RGB", 1765572000012, 2 * kChunk);
    tower_.publish(tower_.image_topic(id), tower_.chunks(id)[1]);
    const fs::path failed = archive() / ingest::failed_path(id);
    ASSERT_TRUE(wait_until([&] { return fs::exists(failed); }, 10s)) << run.log();
    EXPECT_EQ(tower_.fetches().size(), 2u);
    EXPECT_TRUE(fs::exists(failed / ingest::chunk_file_name(1, kChunk)));
    EXPECT_FALSE(fs::exists(archive() / ingest::staging_path(id)));
    // The file is moved first, then the line is logged: wait for it.
    EXPECT_TRUE(wait_until(
        [&] { return run.log().find(id.text() + ": given up") != std::string::npos; }, 5s))
        << run.log();
    ASSERT_EQ(run.terminate(), 0);
    EXPECT_EQ(metric("files_given_up_total"), 1.0);
    EXPECT_EQ(metric("fetches_sent_total"), 2.0);
}

TEST_F(IngestFetchE2E, AFetchTheTowerRefusesGivesTheFileUpAtOnce) {
    auto run = ingest("fetch_after_s = 1\n");
    run.start();
    // Announced, but the tower has no such file (deleted by retention, say).
    const ImageId id{"T01", "RGB", 1765572000013};
    tower_.publish(tower_.cam_event_topic(), R"({"id":"T01/RGB/1765572000013.jxl"})");
    ASSERT_TRUE(wait_until([&] { return fs::exists(archive() / ingest::failed_path(id)); }, 10s))
        << run.log();
    EXPECT_EQ(tower_.fetches().size(), 1u);
    EXPECT_TRUE(wait_until(
        [&] {
            return run.log().find("the tower refused the fetch: no such file") != std::string::npos;
        },
        5s))
        << run.log();
    EXPECT_EQ(run.terminate(), 0);
}

TEST_F(IngestFetchE2E, AHashMismatchDropsTheChunksCountsAndFetchesTheFileAgain) {
    auto run = ingest("fetch_after_s = 30\n");
    run.start();
    const ImageId id = tower_.add_file("ACR", 1765572000014, kChunk + 10);
    auto chunks = tower_.chunks(id);
    // The bytes of chunk 1 damaged on the way: header intact, data not what was hashed.
    chunks[1].back() ^= 0x5a;
    tower_.publish(tower_.image_topic(id), chunks[0]);
    tower_.publish(tower_.image_topic(id), chunks[1]);
    // The refetch goes out at the next scan (not after fetch_after_s), for the whole file.
    ASSERT_TRUE(tower_.wait_fetches(1, 10s)) << run.log();
    EXPECT_FALSE(Json::parse(tower_.fetches()[0]).contains("chunks"));
    ASSERT_TRUE(wait_until([&] { return archived(id); }, 10s)) << run.log();
    EXPECT_EQ(read_file(archive() / ingest::archive_path(id)), tower_.bytes(id));
    ASSERT_EQ(run.terminate(), 0);
    EXPECT_EQ(metric("hash_failures_total"), 1.0);
}

TEST_F(IngestFetchE2E, WithFetchingOffNothingIsAsked) {
    auto run = ingest("fetch = off\nfetch_after_s = 0.1\n");
    run.start();
    const ImageId id = tower_.add_file("RGB", 1765572000015, 10);
    tower_.publish(tower_.cam_event_topic(), tower_.cam_event(id));
    // Ten scans' worth of quiet: a fetch would have gone by now.
    EXPECT_FALSE(tower_.wait_fetches(1, 1500ms));
    EXPECT_TRUE(fs::exists(archive() / ingest::staging_path(id) / "expected"));
    EXPECT_EQ(run.terminate(), 0);
}

}  // namespace
}  // namespace fg::test
