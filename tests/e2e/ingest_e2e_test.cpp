// firegimbal-ingest with one worker against a real mosquitto (docs/ingest.md): chunks in
// any order, duplicates, garbage, a restart in the middle of a file, SIGTERM, metrics.
// The tower's side is tests/support/ingest_tower (a fake tower publishing real chunks).

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "ingest_layout.hpp"
#include "tests/support/ingest_tower.hpp"
#include "tests/support/mosquitto.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr std::uint64_t kChunk = 64 * 1024;

class IngestE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        tower_.connect(broker_.uri());
        write_file(dir_.path() / "ingest.ini",
                   "[metrics]\ntextfile = " + metrics().string() + "\ninterval_s = 0.2\n");
    }
    fs::path archive() const { return dir_.path() / "archive"; }
    fs::path metrics() const { return dir_.path() / "ingest.prom"; }
    IngestUnderTest ingest(std::vector<std::string> extra = {}) {
        std::vector<std::string> args{"-b",          broker_.uri(),
                                      "--archive",   archive().string(),
                                      "-c",          (dir_.path() / "ingest.ini").string(),
                                      "--client-id", "ingest-test"};
        args.insert(args.end(), extra.begin(), extra.end());
        return IngestUnderTest(args, dir_.path() / "ingest.log");
    }
    bool archived(const ImageId& id) const {
        std::error_code ec;
        return fs::exists(archive() / ingest::archive_path(id), ec);
    }
    bool staging_empty() const {
        std::error_code ec;
        for (fs::recursive_directory_iterator it(archive() / ".ingest", ec), end; !ec && it != end;
             it.increment(ec))
            if (it->is_regular_file() && it->path().string().find(".clients") == std::string::npos)
                return false;
        return true;
    }

    TempDir dir_{"fg-ingest"};
    Mosquitto broker_;
    FakeTower tower_{"T01", kChunk};
};

TEST_F(IngestE2E, FilesOfEverySizeArriveByteIdenticalOnceFromShuffledChunksWithDuplicates) {
    auto run = ingest();
    run.start();
    // Empty, one byte, exactly one chunk, one byte over, several chunks.
    const std::vector<std::size_t> sizes{0, 1, kChunk, kChunk + 1, 5 * kChunk + 123, 300'000};
    std::vector<ImageId> ids;
    std::vector<std::pair<std::string, std::string>> messages;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        ids.push_back(tower_.add_file(i % 2 ? "NIR" : "RGB", 1765572000000 + i, sizes[i]));
        for (const auto& c : tower_.chunks(ids.back()))
            messages.emplace_back(tower_.image_topic(ids.back()), c);
    }
    const std::size_t chunks = messages.size();
    // Every third chunk twice, as a resend after an outage would.
    for (std::size_t i = 0; i < chunks; i += 3)
        messages.push_back(messages[i]);
    std::shuffle(messages.begin(), messages.end(), std::mt19937(7));
    tower_.publish_all(messages);

    for (const auto& id : ids)
        ASSERT_TRUE(wait_until([&] { return archived(id); }, 20s)) << id.text() << run.log();
    for (const auto& id : ids)
        EXPECT_EQ(read_file(archive() / ingest::archive_path(id)), tower_.bytes(id)) << id.text();
    EXPECT_TRUE(wait_until([&] { return staging_empty(); }, 5s));
    ASSERT_EQ(run.terminate(), 0) << run.log();
    const std::string m = read_file(metrics());
    EXPECT_EQ(metric_value(m, "firegimbal_ingest_images_archived_total"), double(ids.size()));
    EXPECT_EQ(metric_value(m, "firegimbal_ingest_chunks_received_total"), double(chunks));
    EXPECT_EQ(metric_value(m, "firegimbal_ingest_duplicates_total"),
              double(messages.size() - chunks));
    std::uint64_t bytes = 0;
    for (auto s : sizes)
        bytes += s;
    EXPECT_EQ(metric_value(m, "firegimbal_ingest_bytes_archived_total"), double(bytes));
}

TEST_F(IngestE2E, AGarbledChunkIsCountedAndLoggedAndNothingIsWritten) {
    auto run = ingest();
    run.start();
    const ImageId id = tower_.add_file("RGB", 1765572000001, 1000);
    std::string bad = tower_.chunks(id)[0];
    bad.replace(bad.find("\"index\":0"), 9, "\"index\":7");  // past its count of 1
    tower_.publish(tower_.image_topic(id), bad);
    tower_.publish(tower_.image_topic(id), "no header at all");
    // A chunk of another tower on this tower's topic may not write into its archive.
    FakeTower other("T02", kChunk);
    const ImageId foreign = other.add_file("RGB", 1765572000002, 10);
    tower_.publish(tower_.image_topic(id), other.chunks(foreign)[0]);
    // One connection's messages arrive in order: once this file is in, the others were seen.
    const ImageId good = tower_.add_file("RGB", 1765572000003, 10);
    tower_.publish(tower_.image_topic(good), tower_.chunks(good)[0]);
    ASSERT_TRUE(wait_until([&] { return archived(good); }, 10s)) << run.log();
    EXPECT_FALSE(archived(id));
    EXPECT_FALSE(fs::exists(archive() / "T02"));
    ASSERT_EQ(run.terminate(), 0);
    const std::string m = read_file(metrics());
    EXPECT_EQ(metric_value(m, "firegimbal_ingest_chunks_rejected_total"), 3.0) << m;
    EXPECT_EQ(metric_value(m, "firegimbal_ingest_images_archived_total"), 1.0);
    EXPECT_NE(run.log().find("\"index\" must be an integer"), std::string::npos) << run.log();
}

TEST_F(IngestE2E, ARestartInTheMiddleOfAFileLosesNoChunk) {
    auto run = ingest();
    run.start();
    const ImageId id = tower_.add_file("ACR", 1765572000004, 4 * kChunk);
    const auto chunks = tower_.chunks(id);
    tower_.publish(tower_.image_topic(id), chunks[0]);
    tower_.publish(tower_.image_topic(id), chunks[2]);
    const fs::path staged = archive() / ingest::staging_path(id);
    ASSERT_TRUE(wait_until(
        [&] { return fs::exists(staged / ingest::chunk_file_name(2, 2 * kChunk)); }, 10s));
    ASSERT_EQ(run.terminate(), 0) << run.log();
    // While it is away the broker keeps its session and queues what arrives.
    tower_.publish(tower_.image_topic(id), chunks[1]);
    run.start();
    tower_.publish(tower_.image_topic(id), chunks[3]);
    ASSERT_TRUE(wait_until([&] { return archived(id); }, 10s)) << run.log();
    EXPECT_EQ(read_file(archive() / ingest::archive_path(id)), tower_.bytes(id));
    EXPECT_EQ(run.terminate(), 0);
}

TEST_F(IngestE2E, ItReconnectsAndResubscribesWhenTheBrokerComesBack) {
    auto run = ingest();
    run.start();
    broker_.stop();
    broker_.start();  // the same port, no persistence: the session and subscriptions are gone
    ASSERT_TRUE(wait_until([&] { return count_of(run.log(), "MQTT: subscribed") == 2; }, 15s))
        << run.log();
    tower_.connect(broker_.uri());
    const ImageId id = tower_.add_file("RGB", 1765572000006, 3 * kChunk);
    for (const auto& c : tower_.chunks(id))
        tower_.publish(tower_.image_topic(id), c);
    ASSERT_TRUE(wait_until([&] { return archived(id); }, 10s)) << run.log();
    EXPECT_EQ(run.terminate(), 0);
}

TEST_F(IngestE2E, ABrokerThatIsNotUpYetIsWaitedFor) {
    broker_.stop();
    auto run = ingest();
    Process& p = run.process();
    p = Process::spawn({bin_path("firegimbal-ingest"), "-b", broker_.uri(), "--archive",
                        archive().string(), "--client-id", "ingest-test"},
                       dir_.path() / "ingest.log");
    ASSERT_TRUE(
        wait_until([&] { return run.log().find("cannot connect") != std::string::npos; }, 10s));
    EXPECT_TRUE(p.running());
    broker_.start();
    EXPECT_TRUE(wait_until([&] { return count_of(run.log(), "MQTT: subscribed") == 1; }, 15s))
        << run.log();
    EXPECT_EQ(run.terminate(), 0);
}

TEST_F(IngestE2E, SigtermExitsZeroAndTheMetricsFilePassesPromtool) {
    auto run = ingest();
    run.start();
    const ImageId id = tower_.add_file("RGB", 1765572000005, 10);
    tower_.publish(tower_.image_topic(id), tower_.chunks(id)[0]);
    ASSERT_TRUE(wait_until([&] { return archived(id); }, 10s));
    EXPECT_EQ(run.terminate(), 0) << run.log();
    const std::string m = read_file(metrics());
    for (const char* name :
         {"images_archived_total", "bytes_archived_total", "chunks_received_total",
          "chunks_rejected_total", "duplicates_total", "hash_failures_total", "fetches_sent_total",
          "files_given_up_total", "staged_files"})
        EXPECT_NE(m.find("\n# TYPE firegimbal_ingest_" + std::string(name)), std::string::npos)
            << name;
    EXPECT_NE(m.find("worker=\"ingest-test\""), std::string::npos);
    if (!fs::exists("/usr/bin/promtool")) GTEST_SKIP() << "promtool not installed";
    Process promtool =
        Process::spawn({"/bin/sh", "-c", "promtool check metrics < '" + metrics().string() + "'"},
                       dir_.path() / "promtool.log");
    EXPECT_EQ(promtool.wait_exit(30s), 0) << read_file(dir_.path() / "promtool.log") << m;
}

TEST_F(IngestE2E, ASecondProcessWithTheSameClientIdIsRefusedWith75) {
    auto run = ingest();
    run.start();
    Process second = Process::spawn({bin_path("firegimbal-ingest"), "-b", broker_.uri(),
                                     "--archive", archive().string(), "--client-id", "ingest-test"},
                                    dir_.path() / "second.log");
    EXPECT_EQ(second.wait_exit(10s), 75) << read_file(dir_.path() / "second.log");
    EXPECT_EQ(run.terminate(), 0);
}

TEST_F(IngestE2E, ABadIniValueIsAnErrorNamingTheKeyExit78) {
    write_file(dir_.path() / "ingest.ini", "[ingest]\nfetch_attempts = many\n");
    Process p = Process::spawn({bin_path("firegimbal-ingest"), "-b", broker_.uri(), "--archive",
                                archive().string(), "-c", (dir_.path() / "ingest.ini").string()},
                               dir_.path() / "bad.log");
    EXPECT_EQ(p.wait_exit(10s), 78);
    EXPECT_NE(read_file(dir_.path() / "bad.log").find("[ingest] fetch_attempts = 'many'"),
              std::string::npos)
        << read_file(dir_.path() / "bad.log");
}

}  // namespace
}  // namespace fg::test
