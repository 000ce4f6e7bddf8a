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
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kPrefix = "GGS/FWT/T01/";

class Delivery : public ::testing::Test {
  protected:
    void SetUp() override { broker_.start(); }

    void write_config(const std::string& mqtt_extra = {}) {
        std::ostringstream c;
        c << "[tower]\nname = T01\n"
          << "[capture]\ninterval_s = 0\nsettle_frames = 0\ntrigger_spacing_ms = 50\n"
          << "[storage]\nroot = " << storage().string() << "\n"
          << "[mqtt]\nuri = " << broker_.uri() << "\nstatus_interval_s = 1\n"
          << "reconnect_max_s = 1\nreconnect_min_s = 0.2\n"
          << mqtt_extra << "[sim]\nslew_deg_s = 180\naccel_deg_s2 = 720\nsettle_ms = 100\n";
        for (const char* cam : {"RGB", "NIR"})
            c << "[camera." << cam << "]\nwidth = 160\nheight = 120\n";
        write_file(dir_.path() / "firegimbal.ini", c.str());
    }

    void start_daemon() {
        daemon_ =
            Process::spawn({bin_path("firegimbal"), "--sim", "-c",
                            (dir_.path() / "firegimbal.ini").string(), "--log-level", "debug"},
                           log_path());
    }

    void connect_station() {
        station_.connect(broker_.uri());
        station_.subscribe(kPrefix + "#");
    }

    // Restarts the broker with the station subscribed before the daemon can
    // reconnect (see the top of the file).
    void restart_broker_with_station_first() {
        daemon_.signal(SIGSTOP);
        broker_.start();
        connect_station();
        daemon_.signal(SIGCONT);
    }

    fs::path storage() const { return dir_.path() / "images"; }
    fs::path log_path() const { return dir_.path() / "firegimbal.log"; }
    fs::path journal() const { return storage() / ".outbox" / "outbox.journal"; }
    std::string log() const { return read_file(log_path()); }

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

    bool wait_online(std::chrono::milliseconds timeout = 20s) {
        return station_.wait_for(MqttProbe::message_is(kPrefix + "Availability", "online"), timeout)
            .has_value();
    }

    // CamEvents received so far, duplicates (same id) dropped as a station would.
    std::vector<Json> events() const {
        std::vector<Json> v;
        std::set<std::string> seen;
        for (const auto& r : station_.messages()) {
            if (r.topic != kPrefix + "CamEvent") continue;
            Json j = Json::parse(r.payload);
            if (seen.insert(j.at("id").get<std::string>()).second) v.push_back(std::move(j));
        }
        return v;
    }

    bool announced(const std::string& file, std::chrono::milliseconds timeout) {
        return station_
            .wait_for(
                [&](const Received& r) {
                    return r.topic == kPrefix + "CamEvent" &&
                           r.payload.find("\"file\":\"" + file + "\"") != std::string::npos;
                },
                timeout)
            .has_value();
    }

    void expect_all_announced(const std::vector<std::string>& files) {
        for (const auto& f : files)
            EXPECT_TRUE(announced(f, 30s)) << "no CamEvent for " << f << "\n" << log();
    }

    // In order per camera, seq increasing, the id naming the file.
    void expect_in_order() {
        std::map<std::string, long long> last_ts;
        std::uint64_t last_seq = 0;
        for (const auto& e : events()) {
            const std::string cam = e.at("camera");
            EXPECT_GT(e.at("timestamp").get<long long>(), last_ts[cam]) << "out of order: " << e;
            last_ts[cam] = e.at("timestamp");
            EXPECT_GT(e.at("seq").get<std::uint64_t>(), last_seq) << e;
            last_seq = e.at("seq");
            EXPECT_EQ(e.at("id"), "T01/" + e.at("file").get<std::string>());
        }
    }

    void stop_daemon() {
        daemon_.signal(SIGTERM);
        EXPECT_EQ(daemon_.wait_exit(20s), 0) << log();
    }

    TempDir dir_{"fg-e2e-delivery"};
    Mosquitto broker_;
    MqttProbe station_;
    Process daemon_;
};

TEST_F(Delivery, BrokerKilledAndRestartedLosesNoCamEvent) {
    write_config();
    connect_station();
    start_daemon();
    ASSERT_TRUE(wait_online()) << log();
    ASSERT_TRUE(wait_saved(2)) << log();

    broker_.kill();
    ASSERT_TRUE(wait_saved(saved().size() + 4)) << log();  // captures go on
    restart_broker_with_station_first();

    expect_all_announced(saved());
    expect_in_order();
    auto status = station_.wait_for(
        [](const Received& r) {
            if (r.topic != kPrefix + "Status") return false;
            const auto j = Json::parse(r.payload, nullptr, false);
            return !j.is_discarded() && j.at("broker").at("connected") == true &&
                   j.at("broker").at("reconnects").get<int>() >= 1;
        },
        10s);
    ASSERT_TRUE(status) << log();
    const auto s = Json::parse(status->payload);
    EXPECT_TRUE(s.at("broker").at("disconnected_since").is_null());
    EXPECT_FALSE(s.at("broker").at("last_error").is_null());
    EXPECT_EQ(s.at("counters").at("events_dropped"), 0);
    stop_daemon();
}

TEST_F(Delivery, BrokerFrozenPastKeepaliveThenKilledLosesNoCamEvent) {
    write_config("keepalive_s = 5\n");
    connect_station();
    start_daemon();
    ASSERT_TRUE(wait_online()) << log();
    ASSERT_TRUE(wait_saved(2)) << log();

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
    write_config();
    connect_station();
    start_daemon();
    ASSERT_TRUE(wait_online()) << log();
    ASSERT_TRUE(wait_saved(2)) << log();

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
    daemon_.signal(SIGKILL);
    ASSERT_TRUE(daemon_.wait_exit(10s));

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
    write_config("outbox_max = " + std::to_string(kBound) + "\n");
    broker_.kill();  // down from the start
    start_daemon();
    ASSERT_TRUE(wait_saved(3 * kBound)) << log();
    daemon_.signal(SIGSTOP);
    const std::vector<std::string> offline = saved();
    broker_.start();
    connect_station();
    daemon_.signal(SIGCONT);

    // Captures go on while it reconnects, so which of the newest survive
    // varies; what must hold: some do, at most kBound, never the oldest.
    const std::set<std::string> offline_set(offline.begin(), offline.end());
    ASSERT_TRUE(station_.wait_for(
        [&](const Received& r) {
            if (r.topic != kPrefix + "CamEvent") return false;
            return offline_set.count(Json::parse(r.payload).at("file").get<std::string>()) > 0;
        },
        30s))
        << log();
    const auto status = station_.wait_for(
        [&](const Received& r) {
            if (r.topic != kPrefix + "Status") return false;
            const auto j = Json::parse(r.payload, nullptr, false);
            return !j.is_discarded() && j.at("counters").at("events_dropped").get<std::size_t>() >=
                                            offline.size() - kBound;
        },
        10s);
    ASSERT_TRUE(status) << log();
    std::set<std::string> got;
    for (const auto& e : events())
        got.insert(e.at("file").get<std::string>());
    std::size_t delivered_offline = 0;
    for (const auto& f : offline)
        delivered_offline += got.count(f);
    EXPECT_LE(delivered_offline, kBound);
    EXPECT_EQ(got.count(offline.front()), 0u) << "the oldest should have been dropped";
    EXPECT_LE(Json::parse(status->payload).at("outbox_depth").get<std::size_t>(), kBound);
    expect_in_order();
    stop_daemon();
}

}  // namespace
}  // namespace fg::test
