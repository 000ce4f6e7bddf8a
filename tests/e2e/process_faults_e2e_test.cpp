// Black-box: the daemon process itself killed or stopped at bad moments
// (issue 11, fault injection), the real `firegimbal --sim` against a real
// mosquitto:
//
// - SIGKILL at random points of the save path, many times (random delays from
//   a fixed seed, printed; FG_KILL_SEED overrides it), restarting each time:
//   never a partial `.jxl` under its final name (every one decodes), and after
//   the last restart every file on disk has its CamEvent and every CamEvent
//   names a complete file (a station reconciles ids against the files);
// - SIGTERM while homing waits (the `init` Command, a 60 s wait): exit 0 at
//   once, the journal intact, every image announced.

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <set>
#include <thread>

#include "core/outbox_journal_codec.hpp"
#include "tests/support/saved_images.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

class ProcessFaults : public TowerTest {
  protected:
    ProcessFaults() : TowerTest(Options{.dir_prefix = "fg-e2e-procf"}) {}
    void SetUp() override {
        TowerTest::SetUp();
        // Frames of a few hundred KB: the encoder and the write take long enough
        // for a random kill to land inside them often.
        tower_.config().cameras({"RGB", "NIR"}, 640, 480).set("mqtt", "reconnect_min_s", 0.2);
    }
    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }
    fs::path journal() const { return tower_.storage() / ".outbox" / "outbox.journal"; }
    std::size_t saved() const { return saved_images(tower_.storage()).size(); }

    // SIGKILL `delay_ms` after a reference point, polled each millisecond (wait_until's
    // few ms would blur it): the next image's rename (`after_rename`), or else a temp
    // file of the writer's seen in a camera folder (the write itself). A write too quick
    // for the polling to see: the kill lands 3 s on.
    void kill_in_the_save_path(bool after_rename, int delay_ms) {
        const std::size_t running = saved();
        const auto deadline = std::chrono::steady_clock::now() + 3s;
        const auto reached = [&] {
            return after_rename ? saved() > running : !stray_files(tower_.storage()).empty();
        };
        while (!reached() && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(1ms);
        ASSERT_TRUE(reached() || !after_rename) << "capture stopped\n" << tower_.log();
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));  // the fault's timing
        tower_.process().signal(SIGKILL);
        ASSERT_TRUE(tower_.process().wait_exit(10s));
    }

    // The reconciliation a station makes, ids against files: every file has its
    // CamEvent, every CamEvent names a complete file; every image decodes (those
    // not in `checked` yet are decoded now); nothing else is left.
    void expect_the_station_reconciles(const std::set<std::string>& checked) {
        const Strings files = saved_images(tower_.storage());
        EXPECT_EQ(unannounced(files, events(probe_)), Strings{});
        const std::set<std::string> on_disk(files.begin(), files.end());
        for (const auto& e : events(probe_)) {
            const std::string f = e.at("file");
            ASSERT_EQ(on_disk.count(f), 1u) << "a CamEvent for a file that is not there: " << e;
            EXPECT_EQ(e.at("id"), "T01/" + f);
            EXPECT_EQ(e.at("bytes").get<std::uintmax_t>(), fs::file_size(tower_.storage() / f))
                << e;
        }
        Strings unchecked;
        for (const auto& f : files)
            if (!checked.count(f)) unchecked.push_back(f);
        EXPECT_EQ(undecodable(tower_.storage(), unchecked, dir_.path()), Strings{});
        EXPECT_EQ(stray_files(tower_.storage()), Strings{}) << "temp files left after a stop";
        EXPECT_EQ(parse_outbox_journal(read_file(journal())).damaged_stretches, 0u);
    }
};

std::size_t count_of_messages(const MqttProbe& probe, const MqttProbe::Pred& pred) {
    const auto all = probe.messages();
    return static_cast<std::size_t>(std::count_if(all.begin(), all.end(), pred));
}

unsigned kill_seed() {
    const char* env = std::getenv("FG_KILL_SEED");
    return env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : 20261218u;
}

TEST_F(ProcessFaults, ThirtySigkillsInTheSavePathLeaveNoPartialImageAndEveryFileGetsItsCamEvent) {
    constexpr int kKills = 30;
    const unsigned seed = kill_seed();
    std::cout << "SIGKILL seed " << seed << " (FG_KILL_SEED=" << seed << " repeats this run)\n";
    RecordProperty("kill_seed", std::to_string(seed));
    std::mt19937 rng(seed);
    // After an image appears under its final name its folder fsync, journal append
    // and publish follow within milliseconds, the next camera's encode and write
    // within the trigger spacing (50 ms); a temp file's write lasts a few ms.
    std::uniform_int_distribution<int> delay_ms(0, 60);
    // A gimbal that arrives at once: the cycles are the triggers and the saves.
    tower_.config().set("sim", "slew_deg_s", 720LL).set("sim", "accel_deg_s2", 7200LL);
    tower_.config().set("sim", "settle_ms", 0LL);

    std::set<std::string> checked;  // images already decoded
    int mid_save = 0;               // kills that left a temp file or an unannounced image
    for (int kill = 0; kill < kKills; ++kill) {
        const std::size_t before = saved();
        tower_.start(TowerUnderTest::Launch().quiet());
        ASSERT_TRUE(wait_until([&] { return saved() > before; }, 30s))
            << "kill " << kill << ": no image after the restart\n"
            << tower_.log();
        const int delay = kill % 2 ? delay_ms(rng) : delay_ms(rng) / 20;
        ASSERT_NO_FATAL_FAILURE(kill_in_the_save_path(kill % 2 == 1, delay)) << "kill " << kill;
        if (!stray_files(tower_.storage()).empty() ||
            !unannounced(saved_images(tower_.storage()), events(probe_)).empty())
            ++mid_save;
        // Never a partial image under its final name: what is there decodes whole.
        Strings fresh;
        for (const auto& f : saved_images(tower_.storage()))
            if (checked.insert(f).second) fresh.push_back(f);
        ASSERT_EQ(undecodable(tower_.storage(), fresh, dir_.path()), Strings{})
            << "kill " << kill << " after " << delay << " ms (seed " << seed << ")";
    }

    std::cout << mid_save << " of " << kKills << " kills landed inside a save\n";
    EXPECT_GE(mid_save, 3) << "the kills missed the save path: the test proves little";

    // The last start: it cleans up and announces what the kills left unannounced.
    const auto onlines = [&] {
        return count_of_messages(probe_, MqttProbe::message_is(topic("Availability"), "online"));
    };
    const std::size_t online_before = onlines();
    tower_.start(TowerUnderTest::Launch().quiet());
    ASSERT_TRUE(wait_until([&] { return onlines() > online_before; }, 20s)) << tower_.log();
    const Strings files = saved_images(tower_.storage());
    ASSERT_TRUE(wait_until([&] { return unannounced(files, events(probe_)).empty(); }, 30s))
        << "no CamEvent for " << unannounced(files, events(probe_)).front() << " (seed " << seed
        << ")\n"
        << tower_.log();
    tower_.stop();

    expect_the_station_reconciles(checked);
}

TEST_F(ProcessFaults, ASigtermWhileHomingWaitsExitsAtOnceWithTheJournalIntact) {
    tower_.config().set("homing", "wait_s", 60LL);
    tower_.start();
    ASSERT_TRUE(wait_online(probe_)) << tower_.log();
    ASSERT_TRUE(wait_event(probe_, [](const Json&) { return true; })) << tower_.log();

    MqttProbe commander;
    commander.connect(broker_.uri());
    commander.subscribe(topic("CommandAck"));
    commander.publish(topic("Command"), R"({"cmd":"init","id":"home"})");
    const auto ack = commander.wait_for(MqttProbe::on_topic(topic("CommandAck")), 10s);
    ASSERT_TRUE(ack) << tower_.log();
    EXPECT_NE(ack->payload.find("\"ok\":true"), std::string::npos) << ack->payload;
    const auto waiting = wait_status(probe_, [](const Json& s) {
        return s.at("homing").at("active") == true && !s.at("homing").at("wait_until").is_null();
    });
    ASSERT_TRUE(waiting) << "homing never reached its wait\n" << tower_.log();
    EXPECT_EQ(waiting->at("capture_held"), "homing");

    const auto sent = std::chrono::steady_clock::now();
    tower_.process().signal(SIGTERM);
    EXPECT_EQ(tower_.process().wait_exit(10s), 0) << tower_.log();
    EXPECT_LT(std::chrono::steady_clock::now() - sent, 10s) << "the homing wait held the exit";
    EXPECT_TRUE(tower_.log_shows("homing: cancelled", 1, 1s)) << tower_.log();
    EXPECT_TRUE(probe_.wait_for(MqttProbe::message_is(topic("Availability"), "offline"), 5s));

    const auto contents = parse_outbox_journal(read_file(journal()));
    EXPECT_EQ(contents.damaged_stretches, 0u);
    EXPECT_TRUE(contents.messages.empty()) << "delivered before the exit, yet still journaled";
    const Strings files = saved_images(tower_.storage());
    EXPECT_EQ(unannounced(files, events(probe_)), Strings{});
    EXPECT_EQ(undecodable(tower_.storage(), files, dir_.path()), Strings{});
    EXPECT_EQ(stray_files(tower_.storage()), Strings{});

    // The next start is a normal one: online, capturing, no recovered flood.
    probe_.clear();
    tower_.start();
    ASSERT_TRUE(wait_event(probe_, [](const Json&) { return true; })) << tower_.log();
    for (const auto& e : events(probe_))
        EXPECT_FALSE(e.value("recovered", false)) << "announced twice: " << e;
}

}  // namespace
}  // namespace fg::test
