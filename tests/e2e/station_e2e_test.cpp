// The whole path of issue 14, tower to station archive: two `firegimbal --sim` towers in
// [delivery] mode = full and two firegimbal-ingest workers in one shared subscription,
// against one private mosquitto. The broker is killed and restarted and one worker is
// SIGKILLed (and started again) while the towers capture; at the end every file saved
// on either tower is in the archive, byte-identical, and none was archived twice.
// A file whose CamEvent and chunks the broker acknowledged just before it was killed is
// lost with the broker's memory; the workers' catch-up (the towers' `files` listing)
// finds and fetches it.

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <set>

#include "core/image_chunk.hpp"
#include "ingest_layout.hpp"
#include "tests/support/ingest_tower.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class StationE2E : public TowerTest {
  protected:
    StationE2E() : TowerTest(Options{.dir_prefix = "fg-e2e-station"}) {}

    void SetUp() override {
        TowerTest::SetUp();
        fs::create_directories(dir_.path() / "t2");
        second_.config() = TowerConfig::simulated(second_.storage(), broker_.uri());
        for (TowerConfig* c : {&tower_.config(), &second_.config()}) {
            c->cameras({"RGB", "NIR"}, 320, 240);
            c->set("capture", "interval_s", 0.5)
                .set("delivery", "mode", "full")
                .set("delivery", "chunk_kb", 8LL)
                .set("mqtt", "reconnect_min_s", 0.2);
        }
        second_.config().set("tower", "name", "T02");
        probe_.subscribe("GGS/FWT/T02/#");
    }
    IngestUnderTest worker(const std::string& name) {
        const fs::path ini = dir_.path() / (name + ".ini");
        write_file(ini,
                   "[ingest]\nfetch_after_s = 2\nclaim_timeout_s = 1\nscan_interval_s = 0.2\n"
                   "catch_up_interval_s = 1\ncatch_up_settle_s = 3\n");
        return IngestUnderTest(
            {"-b", broker_.uri(), "--archive", archive().string(), "--group", "station", "-c",
             ini.string(), "--client-id", name, "--log-level", "debug"},
            dir_.path() / (name + ".log"));
    }
    fs::path archive() const { return dir_.path() / "archive"; }
    std::size_t saved_count() const {
        return saved_files(tower_.storage()).size() + saved_files(second_.storage()).size();
    }
    bool wait_saved_more(std::size_t more) {
        const std::size_t target = saved_count() + more;
        return wait_until([&] { return saved_count() >= target; }, 30s);
    }
    void pause_and_drain(const std::string& tower) {
        ASSERT_TRUE(test::pause_and_drain(probe_, tower)) << tower << " never drained\n"
                                                          << log_of(tower);
    }
    std::string log_of(const std::string& tower) const {
        return tower == "T01" ? tower_.log() : second_.log();
    }
    /// Every saved file of `tower` archived, byte-identical (waits for the last ones).
    void expect_archived(const std::string& tower, const TowerUnderTest& t,
                         const std::string& worker_logs) {
        const auto files = saved_files(t.storage());
        ASSERT_GT(files.size(), 10u) << tower << " saved too little to judge";
        for (const std::string& f : files) {
            const auto id = parse_image_id(tower + "/" + f);
            ASSERT_TRUE(id) << f;
            const fs::path in_archive = archive() / ingest::archive_path(*id);
            ASSERT_TRUE(wait_until([&] { return fs::exists(in_archive); }, 30s))
                << id->text() << " never reached the archive\n"
                << worker_logs << t.log();
            EXPECT_EQ(read_file(in_archive), read_file(t.storage() / f)) << id->text();
            EXPECT_LE(count_of(worker_logs, id->text() + ": archived,"), 1u)
                << id->text() << " was archived twice";
        }
        EXPECT_EQ(saved_files(archive() / tower), files) << "the archive holds other files";
    }

    TowerUnderTest second_{dir_.path() / "t2"};
};

TEST_F(StationE2E, EveryFileOfTwoTowersArrivesOnceThroughABrokerRestartAndAWorkerKill) {
    auto a = worker("w1");
    auto b = worker("w2");
    a.start();
    b.start();
    tower_.start();
    second_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    ASSERT_TRUE(wait_saved_more(8)) << tower_.log() << second_.log();

    broker_.kill();  // both towers keep capturing; their chunks wait in the image lanes
    ASSERT_TRUE(wait_saved_more(6)) << tower_.log() << second_.log();
    // The test's mosquitto keeps no sessions across a restart (as a broker without
    // persistence): the station subscribes again before the towers may publish, or what
    // they publish meanwhile reaches nobody (docs/ingest.md "The broker").
    const std::size_t a_subscribed = count_of(a.log(), "MQTT: subscribed");
    const std::size_t b_subscribed = count_of(b.log(), "MQTT: subscribed");
    tower_.process().signal(SIGSTOP);
    second_.process().signal(SIGSTOP);
    broker_.start();
    connect_probe();
    probe_.subscribe("GGS/FWT/T02/#");
    const bool resubscribed = wait_until(
        [&] {
            return count_of(a.log(), "MQTT: subscribed") > a_subscribed &&
                   count_of(b.log(), "MQTT: subscribed") > b_subscribed;
        },
        30s);
    tower_.process().signal(SIGCONT);
    second_.process().signal(SIGCONT);
    ASSERT_TRUE(resubscribed) << a.log() << b.log();
    ASSERT_TRUE(wait_saved_more(6)) << tower_.log() << second_.log();

    a.process().signal(SIGKILL);  // mid-run: chunks staged, maybe a claim held
    ASSERT_EQ(a.process().wait_exit(5s), 128 + SIGKILL);
    ASSERT_TRUE(wait_saved_more(6)) << tower_.log() << second_.log();
    a.start();  // its session (what it had in flight, what queued meanwhile) comes back

    pause_and_drain("T01");
    pause_and_drain("T02");
    const std::string logs = a.log() + b.log();
    expect_archived("T01", tower_, logs);
    expect_archived("T02", second_, logs);
    tower_.stop();
    second_.stop();
    EXPECT_EQ(a.terminate(), 0);
    EXPECT_EQ(b.terminate(), 0);
}

}  // namespace
}  // namespace fg::test
