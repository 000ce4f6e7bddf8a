// Two firegimbal-ingest workers sharing the load with an MQTT 5 shared subscription
// (--group) and one archive (docs/ingest.md "Several workers"): every file arrives
// exactly once, also when one worker is SIGKILLed in the middle and started again.

#include <gtest/gtest.h>
#include <signal.h>

#include <thread>

#include "ingest_layout.hpp"
#include "tests/support/ingest_tower.hpp"
#include "tests/support/mosquitto.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr std::uint64_t kChunk = 16 * 1024;

class IngestWorkersE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        tower_.connect(broker_.uri());
    }
    // fetch_after_s: how long a file may wait for its chunks before a worker fetches it.
    IngestUnderTest worker(const std::string& name, int fetch_after_s = 1) {
        const fs::path ini = dir_.path() / (name + ".ini");
        write_file(ini, "[ingest]\nfetch_after_s = " + std::to_string(fetch_after_s) +
                            "\nclaim_timeout_s = 1\nscan_interval_s = 0.2\n"
                            "[metrics]\ntextfile = " +
                            metrics(name).string() + "\ninterval_s = 0.2\n");
        return IngestUnderTest({"-b", broker_.uri(), "--archive", archive().string(), "--group",
                                "station", "-c", ini.string(), "--client-id", name},
                               dir_.path() / (name + ".log"));
    }
    fs::path archive() const { return dir_.path() / "archive"; }
    fs::path metrics(const std::string& name) const { return dir_.path() / (name + ".prom"); }
    double metric(const std::string& worker, const std::string& name) const {
        return metric_value(read_file(metrics(worker)), "firegimbal_ingest_" + name);
    }
    std::vector<ImageId> add_files(std::size_t n, UnixMs first) {
        std::vector<ImageId> ids;
        for (std::size_t i = 0; i < n; ++i)
            ids.push_back(tower_.add_file(i % 3 ? "RGB" : "NIR", first + i, 3 * kChunk + 7 * i));
        return ids;
    }
    void publish(const std::vector<ImageId>& ids) {
        std::vector<std::pair<std::string, std::string>> messages;
        for (const auto& id : ids) {
            messages.emplace_back(tower_.cam_event_topic(), tower_.cam_event(id));
            for (const auto& c : tower_.chunks(id))
                messages.emplace_back(tower_.image_topic(id), c);
        }
        tower_.publish_all(messages, 16);
    }
    std::size_t archived(const std::vector<ImageId>& ids) const {
        std::size_t n = 0;
        std::error_code ec;
        for (const auto& id : ids)
            n += fs::exists(archive() / ingest::archive_path(id), ec) ? 1 : 0;
        return n;
    }
    bool staging_empty() const {
        std::error_code ec;
        for (fs::recursive_directory_iterator it(archive() / ".ingest", ec), end; !ec && it != end;
             it.increment(ec))
            if (it->is_regular_file() && it->path().string().find(".clients") == std::string::npos)
                return false;
        return true;
    }
    void expect_identical(const std::vector<ImageId>& ids) const {
        for (const auto& id : ids)
            EXPECT_EQ(read_file(archive() / ingest::archive_path(id)), tower_.bytes(id))
                << id.text();
    }

    TempDir dir_{"fg-ingest-workers"};
    Mosquitto broker_;
    FakeTower tower_{"T01", kChunk};
};

TEST_F(IngestWorkersE2E, TwoWorkersShareTheLoadAndEveryFileArrivesExactlyOnce) {
    // No fetch within the test: a slow run (TSan) must not have the tower send chunks
    // again, which would count as duplicates. A duplicate here is then a message that
    // the broker handed to both workers.
    constexpr int kNoFetchWithinTheTest = 120;
    auto a = worker("w1", kNoFetchWithinTheTest);
    auto b = worker("w2", kNoFetchWithinTheTest);
    a.start();
    b.start();
    const auto ids = add_files(40, 1765572100000);
    publish(ids);
    ASSERT_TRUE(wait_until([&] { return archived(ids) == ids.size(); }, 20s)) << a.log() << b.log();
    expect_identical(ids);
    EXPECT_TRUE(wait_until([&] { return staging_empty(); }, 5s));
    ASSERT_EQ(a.terminate(), 0);
    ASSERT_EQ(b.terminate(), 0);
    // The broker handed each message to one of them: both did some of the work.
    EXPECT_GT(metric("w1", "chunks_received_total"), 0);
    EXPECT_GT(metric("w2", "chunks_received_total"), 0);
    double chunks = 0;
    for (const auto& id : ids)
        chunks += double(tower_.chunks(id).size());
    EXPECT_EQ(metric("w1", "chunks_received_total") + metric("w2", "chunks_received_total"),
              chunks);
    EXPECT_EQ(metric("w1", "images_archived_total") + metric("w2", "images_archived_total"), 40.0);
    EXPECT_EQ(metric("w1", "duplicates_total") + metric("w2", "duplicates_total"), 0.0)
        << a.log() << b.log();
    EXPECT_TRUE(tower_.fetches().empty()) << tower_.fetches().front();
}

TEST_F(IngestWorkersE2E, AWorkerKilledMidRunLosesNothingTheOtherAndItsRestartFinish) {
    auto a = worker("w1");
    auto b = worker("w2");
    a.start();
    b.start();
    const auto first = add_files(30, 1765572200000);
    const auto second = add_files(30, 1765572300000);
    // Killed while the first batch is still arriving (chunks staged, files claimed).
    std::thread publisher([&] { publish(first); });
    const bool some = wait_until([&] { return archived(first) >= 5; }, 20s);
    a.process().signal(SIGKILL);
    const std::size_t at_kill = archived(first);
    publisher.join();
    ASSERT_TRUE(some) << a.log();
    ASSERT_EQ(a.process().wait_exit(5s), 128 + SIGKILL);
    EXPECT_LT(at_kill, first.size()) << "not killed mid-run";
    publish(second);
    // The same client id: the broker hands it its session (what it had in flight, what
    // queued meanwhile); a chunk it had acknowledged but not staged is fetched.
    a.start();
    auto all = first;
    all.insert(all.end(), second.begin(), second.end());
    ASSERT_TRUE(wait_until([&] { return archived(all) == all.size(); }, 25s))
        << "archived " << archived(all) << " of " << all.size() << "\n"
        << a.log() << b.log();
    expect_identical(all);
    EXPECT_TRUE(wait_until([&] { return staging_empty(); }, 5s));
    EXPECT_EQ(a.terminate(), 0);
    EXPECT_EQ(b.terminate(), 0);
}

}  // namespace
}  // namespace fg::test
