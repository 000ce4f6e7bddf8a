// Black-box: the CamEvent delivery guarantee of the real `firegimbal --sim`
// against a real mosquitto WITHOUT persistence (a restart forgets every
// session and in-flight message). Every file saved is announced, in order
// per camera, across a broker crash, a frozen broker, a daemon SIGKILLed while
// the broker is down, and past the outbox bound the oldest are dropped and
// counted.
//
// The station must be subscribed before the daemon reconnects, or a
// non-persistent broker would accept (and acknowledge) CamEvents nobody
// receives. So while the broker restarts the daemon is SIGSTOPped; it keeps
// its state and carries on when continued, as after any long scheduling stall.

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <map>
#include <set>

#include "core/outbox_journal_codec.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class Delivery : public TowerTest {
  protected:
    Delivery() : TowerTest(Options{.connect_probe = false, .dir_prefix = "fg-e2e-delivery"}) {}

    void write_config(const std::function<void(TowerConfig&)>& mqtt_extra = {}) {
        tower_.config().set("mqtt", "reconnect_min_s", 0.2);
        if (mqtt_extra) mqtt_extra(tower_.config());
    }

    void start_daemon() { tower_.start(); }

    void connect_station() { connect_probe(); }

    // Restarts the broker with the station subscribed before the daemon can
    // reconnect (see the top of the file).
    void restart_broker_with_station_first() {
        daemon().signal(SIGSTOP);
        broker_.start();
        connect_station();
        daemon().signal(SIGCONT);
    }

    fs::path storage() const { return tower_.storage(); }
    fs::path journal() const { return storage() / ".outbox" / "outbox.journal"; }
    std::string log() const { return tower_.log(); }

    // How many of `files` (oldest first) were queued in the outbox by now: up to the
    // newest one the journal names (queued ones, and older ones queued and dropped).
    std::size_t queued_up_to(const std::vector<std::string>& files) const {
        const auto journaled = parse_outbox_journal(read_file(journal())).messages;
        std::size_t n = 0;
        for (std::size_t i = 0; i < files.size(); ++i) {
            for (const auto& m : journaled)
                if (m.payload.find("\"" + files[i] + "\"") != std::string::npos) n = i + 1;
        }
        return n;
    }

    // Saved images, relative to the root ("RGB/<ms>.jxl"), oldest first.
    std::vector<std::string> saved() const {
        std::vector<std::string> v;
        for (const auto& dir : {"RGB", "NIR"}) {
            if (!fs::exists(storage() / dir)) continue;
            for (const auto& f : fs::directory_iterator(storage() / dir)) {
                if (f.path().extension() == ".jxl")
                    v.push_back(fs::relative(f.path(), storage()).string());
            }
        }
        std::sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) {
            return fs::path(a).stem().string() < fs::path(b).stem().string();
        });
        return v;
    }

    bool wait_saved(std::size_t n, std::chrono::milliseconds timeout = 60s) {
        return wait_until([&] { return saved().size() >= n; }, timeout);
    }

    // The seq of every CamEvent received, in arrival order (duplicates too): for a failure.
    std::string arrivals() const {
        std::string text = "arrivals (seq, retained):";
        for (const auto& r : station_.messages()) {
            if (r.topic != topic("CamEvent")) continue;
            text += " " + std::to_string(Json::parse(r.payload).at("seq").get<std::uint64_t>()) +
                    (r.retained ? "r" : "");
        }
        return text;
    }

    // CamEvents received so far, duplicates (same id) dropped as a station would.
    std::vector<Json> events() const {
        std::vector<Json> v;
        std::set<std::string> seen;
        for (const auto& r : station_.messages()) {
            if (r.topic != topic("CamEvent")) continue;
            Json j = Json::parse(r.payload);
            if (seen.insert(j.at("id").get<std::string>()).second) v.push_back(std::move(j));
        }
        return v;
    }

    bool announced(const std::string& file, std::chrono::milliseconds timeout) {
        return station_
            .wait_for(
                [&](const Received& r) {
                    return r.topic == topic("CamEvent") &&
                           r.payload.find("\"file\":\"" + file + "\"") != std::string::npos;
                },
                timeout)
            .has_value();
    }

    void expect_all_announced(const std::vector<std::string>& files) {
        for (const auto& f : files)
            EXPECT_TRUE(announced(f, 30s)) << "no CamEvent for " << f << "\n" << log();
    }

    // In order per camera, seq increasing, the id naming the file. Delivery is at least
    // once (docs/mqtt-api.md): a CamEvent the broker had when the link dropped, before its
    // PUBACK reached the daemon, is sent again after the reconnect (1 2 1 2), and a station
    // drops it by id; the order is that of the first arrivals.
    void expect_in_order() {
        std::map<std::string, long long> last_ts;
        std::uint64_t last_seq = 0;
        std::set<std::string> seen;
        for (const auto& e : events()) {
            if (!seen.insert(e.at("id").get<std::string>()).second) continue;
            const std::string cam = e.at("camera");
            EXPECT_GT(e.at("timestamp").get<long long>(), last_ts[cam]) << "out of order: " << e;
            last_ts[cam] = e.at("timestamp");
            EXPECT_GT(e.at("seq").get<std::uint64_t>(), last_seq) << e << "\n" << arrivals();
            last_seq = e.at("seq");
            EXPECT_EQ(e.at("id"), "T01/" + e.at("file").get<std::string>());
        }
    }

    void stop_daemon() { tower_.stop(); }

    // The station first, then the tower; back once it is online and has saved two frames.
    void start_online(const std::function<void(TowerConfig&)>& mqtt_extra = {}) {
        write_config(mqtt_extra);
        connect_station();
        start_daemon();
        ASSERT_TRUE(wait_online(station_)) << log();
        ASSERT_TRUE(wait_saved(2)) << log();
    }

    Process& daemon() { return tower_.process(); }
    MqttProbe& station_ = probe_;  // the ground station
};

TEST_F(Delivery, BrokerKilledAndRestartedLosesNoCamEvent) {
    ASSERT_NO_FATAL_FAILURE(start_online());

    broker_.kill();
    ASSERT_TRUE(wait_saved(saved().size() + 4)) << log();  // captures go on
    restart_broker_with_station_first();

    expect_all_announced(saved());
    expect_in_order();
    auto s = wait_status(station_, [](const Json& j) {
        return j.at("broker").at("connected") == true &&
               j.at("broker").at("reconnects").get<int>() >= 1;
    });
    ASSERT_TRUE(s) << log();
    EXPECT_TRUE(s->at("broker").at("disconnected_since").is_null());
    EXPECT_FALSE(s->at("broker").at("last_error").is_null());
    EXPECT_EQ(s->at("counters").at("events_dropped"), 0);
    stop_daemon();
}

TEST_F(Delivery, BrokerFrozenPastKeepaliveThenKilledLosesNoCamEvent) {
    ASSERT_NO_FATAL_FAILURE(
        start_online([](TowerConfig& c) { c.set("mqtt", "keepalive_s", 5LL); }));

    broker_.pause();  // TCP stays open; nothing is acknowledged
    // The daemon notices the silent link by the keep-alive (about 1.5-2.6 x 5 s).
    ASSERT_TRUE(
        wait_until([&] { return log().find("MQTT: disconnected") != std::string::npos; }, 30s))
        << log();
    const std::size_t frozen_saved = saved().size();
    broker_.kill();
    ASSERT_TRUE(wait_saved(frozen_saved + 2)) << log();
    restart_broker_with_station_first();

    expect_all_announced(saved());
    expect_in_order();
    stop_daemon();
}

TEST_F(Delivery, DaemonKilledWhileBrokerDownDeliversAfterRestart) {
    ASSERT_NO_FATAL_FAILURE(start_online());

    broker_.kill();
    ASSERT_TRUE(wait_saved(saved().size() + 4)) << log();
    const std::vector<std::string> undelivered = saved();
    // Each is in the journal (fsynced) before its CamEvent would be sent.
    ASSERT_TRUE(wait_until(
        [&] {
            const std::string j = read_file(journal());
            return std::all_of(undelivered.begin(), undelivered.end(),
                               [&](const auto& f) { return j.find(f) != std::string::npos; });
        },
        10s));
    daemon().signal(SIGKILL);
    ASSERT_TRUE(daemon().wait_exit(10s));

    broker_.start();
    connect_station();
    start_daemon();
    expect_all_announced(undelivered);
    expect_in_order();  // seq continues across the restart
    EXPECT_NE(log().find("recovered from"), std::string::npos) << log();
    stop_daemon();
}

TEST_F(Delivery, PastTheOutboxBoundTheOldestAreDroppedAndCounted) {
    constexpr std::size_t kBound = 8;
    write_config(
        [&](TowerConfig& c) { c.set("mqtt", "outbox_max", static_cast<long long>(kBound)); });
    broker_.kill();  // down from the start
    start_daemon();
    ASSERT_TRUE(wait_saved(3 * kBound)) << log();
    daemon().signal(SIGSTOP);
    const std::vector<std::string> offline = saved();
    // Images renamed into place whose CamEvent was not queued yet when the daemon stopped
    // (the worker's rename comes a moment before the control thread's push): they join the
    // outbox after SIGCONT, possibly after the reconnect has sent the kBound queued ones.
    const std::size_t queued = queued_up_to(offline);
    ASSERT_GT(queued, kBound) << "the journal names too few of the images saved offline";
    const std::size_t not_yet_queued = offline.size() - queued;
    broker_.start();
    connect_station();
    daemon().signal(SIGCONT);

    // Captures go on while it reconnects, so which of the newest survive
    // varies; what must hold: some do, at most kBound (plus those not queued
    // yet at the stop), never the oldest.
    const std::set<std::string> offline_set(offline.begin(), offline.end());
    ASSERT_TRUE(wait_event(station_, [&](const Json& e) {
        return offline_set.count(e.at("file").get<std::string>()) > 0;
    })) << log();
    const auto status = wait_status(station_, [&](const Json& j) {
        return j.at("counters").at("events_dropped").get<std::size_t>() >= offline.size() - kBound;
    });
    ASSERT_TRUE(status) << log();
    std::set<std::string> got;
    for (const auto& e : events())
        got.insert(e.at("file").get<std::string>());
    std::size_t delivered_offline = 0;
    for (const auto& f : offline)
        delivered_offline += got.count(f);
    EXPECT_LE(delivered_offline, kBound + not_yet_queued)
        << not_yet_queued << " image(s) were not queued yet at the stop";
    EXPECT_EQ(got.count(offline.front()), 0u) << "the oldest should have been dropped";
    EXPECT_LE(status->at("outbox_depth").get<std::size_t>(), kBound);
    expect_in_order();
    stop_daemon();
}

}  // namespace
}  // namespace fg::test
