// Black-box: broker faults (issue 11, fault injection) on the real
// `firegimbal --sim` against a real mosquitto, beyond a kill or a freeze
// (delivery_e2e_test):
//
// - the broker restarted WITHOUT its persistence: every session, subscription
//   and retained message is forgotten. The daemon subscribes again (a Command
//   still works), publishes its retained `online` and Status again (a station
//   subscribing afterwards gets both as retained), and the outbox delivers every
//   CamEvent;
// - the tower's credentials revoked while connected (password file changed and
//   SIGHUP: mosquitto 2 disconnects a client whose login no longer passes): the
//   log and the next Status name the refusal, capture and journaling go on, and
//   once the credentials are restored every image is announced;
// - SIGTERM during a broker outage: exit 0 at once, the journal intact with every
//   undelivered CamEvent, all delivered after the next start.
//
// After each, every image on disk decodes (djxl) and has its CamEvent.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "core/outbox_journal_codec.hpp"
#include "tests/support/saved_images.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Strings = std::vector<std::string>;

bool all_announced(const MqttProbe& station, const fs::path& root) {
    return unannounced(saved_images(root), events(station)).empty();
}

// Every final image decodes, has its CamEvent, and nothing else is in the folders.
void expect_everything_saved_is_intact_and_announced(const MqttProbe& station, const fs::path& root,
                                                     const fs::path& scratch,
                                                     const std::string& log) {
    const Strings files = saved_images(root);
    ASSERT_FALSE(files.empty()) << log;
    EXPECT_TRUE(wait_until([&] { return all_announced(station, root); }, 30s))
        << "no CamEvent for " << unannounced(files, events(station)).front() << "\n"
        << log;
    EXPECT_EQ(undecodable(root, files, scratch), Strings{});
    EXPECT_EQ(stray_files(root), Strings{});
}

class BrokerFaults : public TowerTest {
  protected:
    BrokerFaults() : TowerTest(Options{.connect_probe = false, .dir_prefix = "fg-e2e-brokerf"}) {}

    void SetUp() override {
        TowerTest::SetUp();
        tower_.config().set("mqtt", "reconnect_min_s", 0.2);
    }
    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }
    std::size_t saved() const { return saved_images(tower_.storage()).size(); }
    bool wait_saved(std::size_t n) {
        return wait_until([&] { return saved() >= n; }, 60s);
    }
    fs::path journal() const { return tower_.storage() / ".outbox" / "outbox.journal"; }
    // Every image on disk has its CamEvent in the journal (written before it is sent).
    bool journaled(const Strings& files) const {
        const auto contents = parse_outbox_journal(read_file(journal()));
        std::size_t found = 0;
        for (const auto& f : files)
            for (const auto& m : contents.messages)
                found += m.payload.find("\"file\":\"" + f + "\"") != std::string::npos;
        return found == files.size();
    }
    // A non-persistent broker acknowledges a CamEvent nobody is subscribed to:
    // the station is back before the daemon may reconnect (delivery_e2e_test).
    void start_broker_with_station_first() {
        tower_.process().signal(SIGSTOP);
        broker_.start();
        connect_probe();
        tower_.process().signal(SIGCONT);
    }
    MqttProbe& station_ = probe_;  // never cleared: every CamEvent of the run
};

TEST_F(BrokerFaults,
       ARestartWithoutPersistenceIsResubscribedRepublishesRetainedStateAndLosesNoCamEvent) {
    connect_probe();
    tower_.start();
    ASSERT_TRUE(wait_online(station_)) << tower_.log();
    ASSERT_TRUE(wait_saved(2)) << tower_.log();

    broker_.stop();  // a clean restart; persistence is off: everything is forgotten
    ASSERT_TRUE(wait_saved(saved() + 2)) << "capture stopped with the broker\n" << tower_.log();
    start_broker_with_station_first();
    ASSERT_TRUE(station_.wait_for(MqttProbe::message_is(topic("Availability"), "online"), 20s))
        << tower_.log();

    // A fresh broker has no subscription of the tower's: a Command answered proves
    // it subscribed again. Sent until answered: the SUBSCRIBE follows `online`.
    MqttProbe commander;
    commander.connect(broker_.uri());
    commander.subscribe(topic("CommandAck"));
    std::optional<Received> ack;
    for (int i = 0; i < 20 && !ack; ++i) {
        commander.publish(topic("Command"), R"({"cmd":"point","heading":90,"id":"after-restart-)" +
                                                std::to_string(i) + "\"}");
        ack = commander.wait_for(MqttProbe::on_topic(topic("CommandAck")), 1s);
    }
    ASSERT_TRUE(ack) << "no CommandAck: the daemon did not subscribe again\n" << tower_.log();
    EXPECT_NE(ack->payload.find("\"ok\":true"), std::string::npos) << ack->payload;
    EXPECT_TRUE(wait_status(station_, [](const Json& s) { return s.at("mode") == "point"; }))
        << tower_.log();

    // The broker forgot the retained messages: a station subscribing now gets
    // them anyway, because the daemon published them again.
    MqttProbe late;
    late.connect(broker_.uri());
    late.subscribe(topic("#"));
    const auto online = late.wait_for(
        [](const Received& r) { return r.topic == topic("Availability") && r.retained; }, 10s);
    ASSERT_TRUE(online) << "no retained Availability after the restart";
    EXPECT_EQ(online->payload, "online");
    EXPECT_TRUE(late.wait_for(
        [](const Received& r) { return r.topic == topic("Status") && r.retained; }, 10s))
        << "no retained Status after the restart";

    tower_.stop();
    expect_everything_saved_is_intact_and_announced(station_, tower_.storage(), dir_.path(),
                                                    tower_.log());
}

TEST_F(BrokerFaults,
       ASigtermDuringABrokerOutageExitsAtOnceKeepsTheJournalAndDeliversAfterTheNextStart) {
    connect_probe();
    tower_.start();
    ASSERT_TRUE(wait_online(station_)) << tower_.log();
    ASSERT_TRUE(wait_saved(2)) << tower_.log();

    broker_.kill();
    ASSERT_TRUE(wait_saved(saved() + 3)) << tower_.log();
    const Strings offline = saved_images(tower_.storage());
    ASSERT_TRUE(wait_until([&] { return journaled(unannounced(offline, events(station_))); }, 10s))
        << "an undelivered CamEvent is not in the journal";

    const auto sent = std::chrono::steady_clock::now();
    tower_.process().signal(SIGTERM);
    EXPECT_EQ(tower_.process().wait_exit(10s), 0) << tower_.log();
    EXPECT_LT(std::chrono::steady_clock::now() - sent, 10s);
    EXPECT_TRUE(tower_.log_shows("broker unreachable", 1, 1s)) << tower_.log();

    // Intact: no damaged stretch, every image not yet announced is in it.
    const Strings files = saved_images(tower_.storage());
    const Strings undelivered = unannounced(files, events(station_));
    ASSERT_FALSE(undelivered.empty());
    const auto contents = parse_outbox_journal(read_file(journal()));
    EXPECT_EQ(contents.damaged_stretches, 0u);
    EXPECT_TRUE(journaled(undelivered));

    broker_.start();
    connect_probe();
    tower_.start();
    ASSERT_TRUE(wait_online(station_)) << tower_.log();
    for (const auto& f : undelivered)
        EXPECT_TRUE(wait_event(station_, [&](const Json& e) { return e.at("file") == f; }))
            << "no CamEvent for " << f << " after the restart\n"
            << tower_.log();
    tower_.stop();
    expect_everything_saved_is_intact_and_announced(station_, tower_.storage(), dir_.path(),
                                                    tower_.log());
}

// A broker that demands a login (a password file), a station
// with its own login, and the tower T01's password in a file of its own.
class RevokedCredentials : public ::testing::Test {
  protected:
    void SetUp() override {
        Mosquitto::add_password(passwords(), "T01", "right-pw");
        Mosquitto::add_password(passwords(), "station", "station-pw");
        broker_ = std::make_unique<Mosquitto>(
            Mosquitto::Options{.persistence = false,
                               .allow_anonymous = false,
                               .extra_config = {"password_file " + passwords().string()}});
        broker_->start();
        station_.set_credentials("station", "station-pw");
        station_.connect(broker_->uri());
        station_.subscribe(topic("#"));
        write_file(dir_.path() / "tower.pw", "right-pw\n");
        tower_.config() = TowerConfig::simulated(tower_.storage(), broker_->uri())
                              .set("mqtt", "reconnect_min_s", 0.2)
                              .set("mqtt", "username", "T01")
                              .set("mqtt", "password_file", (dir_.path() / "tower.pw").string());
    }
    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }
    fs::path passwords() const { return dir_.path() / "passwd"; }

    TempDir dir_{"fg-e2e-revoked"};
    std::unique_ptr<Mosquitto> broker_;
    MqttProbe station_;  // never cleared
    TowerUnderTest tower_{dir_.path()};
};

TEST_F(RevokedCredentials, AreReportedCaptureGoesOnAndEverythingIsDeliveredOnceRestored) {
    tower_.start();
    ASSERT_TRUE(wait_online(station_)) << tower_.log();
    ASSERT_TRUE(station_.wait_for(MqttProbe::on_topic(topic("CamEvent")), 30s)) << tower_.log();

    // The operator changes T01's password on the broker only.
    Mosquitto::add_password(passwords(), "T01", "new-pw");
    broker_->reload();
    ASSERT_TRUE(tower_.log_shows("MQTT: disconnected")) << tower_.log();
    ASSERT_TRUE(tower_.log_shows("refused: not authorized")) << tower_.log();
    // Capture and journaling go on while every login is refused.
    const std::size_t at_refusal = saved_images(tower_.storage()).size();
    ASSERT_TRUE(
        wait_until([&] { return saved_images(tower_.storage()).size() >= at_refusal + 4; }, 30s))
        << tower_.log();
    EXPECT_TRUE(tower_.log_shows("(attempt 2)")) << "not logged again\n" << tower_.log();
    EXPECT_TRUE(tower_.process().running());

    Mosquitto::add_password(passwords(), "T01", "right-pw");  // restored
    broker_->reload();
    const auto status = wait_status(
        station_,
        [](const Json& s) {
            return s.at("broker").at("connected") == true &&
                   s.at("broker").at("failed_connects").get<int>() >= 2;
        },
        30s);
    ASSERT_TRUE(status) << tower_.log();
    const Json b = status->at("broker");
    EXPECT_NE(b.at("last_error").get<std::string>().find("not authorized"), std::string::npos) << b;
    EXPECT_GE(b.at("failed_connects").get<int>(), 2) << b;
    EXPECT_GE(b.at("reconnects").get<int>(), 1) << b;
    EXPECT_EQ(status->at("counters").at("events_dropped"), 0) << *status;

    tower_.stop();
    expect_everything_saved_is_intact_and_announced(station_, tower_.storage(), dir_.path(),
                                                    tower_.log());
}

}  // namespace
}  // namespace fg::test
