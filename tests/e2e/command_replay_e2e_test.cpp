// Black-box: stale, repeated and re-sent operator input against the real
// `firegimbal --sim` over a real mosquitto (issue 9 items 4 and 8).
//   - a Command whose `ts` is older than [mqtt] command_max_age_s is refused as
//     "expired", also when the broker queued it while the tower was away;
//   - a repeated Command `id` gets the first answer again and does not run again;
//   - firegimbalctl always sends `ts`, and on MQTT 5 an expiry the broker honours;
//   - a fresh ControlCode / TargetHDG with an unchanged value still acts.

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
using Json = nlohmann::json;
namespace fs = std::filesystem;

const std::string kPrefix = "GGS/FWT/T01/";
constexpr int kMaxAgeS = 60;

std::int64_t unix_ms_now() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

// One cycle at start, then (interval 1 h) only when control changes.
std::string replay_config(const fs::path& storage, const std::string& uri, double max_age_s,
                          double resume_after_s) {
    std::ostringstream c;
    c << "[tower]\nname = T01\n"
      << "[capture]\ninterval_s = 3600\nsettle_frames = 0\ntrigger_spacing_ms = 50\n"
      << "[sweep]\nresume_after_s = " << resume_after_s << "\n"
      << "[storage]\nroot = " << storage.string() << "\n"
      << "[mqtt]\nuri = " << uri << "\nstatus_interval_s = 1\nreconnect_max_s = 1\n"
      << "command_max_age_s = " << max_age_s << "\n"
      << "[sim]\nslew_deg_s = 360\naccel_deg_s2 = 1440\nsettle_ms = 50\n"
      << "[camera.RGB]\nwidth = 160\nheight = 120\n";
    return c.str();
}

class CommandReplayE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        probe_.connect(broker_.uri());
        probe_.subscribe(kPrefix + "#");
        configure(kMaxAgeS, 0);
    }

    void configure(double max_age_s, double resume_after_s) {
        write_file(ini(),
                   replay_config(dir_.path() / "images", broker_.uri(), max_age_s, resume_after_s));
    }
    std::string ini() const { return (dir_.path() / "firegimbal.ini").string(); }

    void start_daemon() {
        probe_.clear();
        daemon_ = Process::spawn(
            {bin_path("firegimbal"), "--sim", "-c", ini(), "--log-level", "debug"}, log_path());
        ASSERT_TRUE(probe_.wait_for(
            [](const Received& r) {
                return r.topic == kPrefix + "Availability" && r.payload == "online" && !r.retained;
            },
            15s))
            << log();
    }

    void stop_daemon() {
        daemon_.signal(SIGTERM);
        ASSERT_EQ(daemon_.wait_exit(20s), 0) << log();
    }

    fs::path log_path() const { return dir_.path() / "firegimbal.log"; }
    std::string log() const { return read_file(log_path()); }

    // The CommandAck carrying `id`, received from now on or already.
    Json ack_for(const Json& id, std::chrono::milliseconds timeout = 10s) {
        auto ack = probe_.wait_for(
            [&](const Received& r) {
                if (r.topic != kPrefix + "CommandAck") return false;
                auto j = Json::parse(r.payload, nullptr, false);
                return !j.is_discarded() && j.value("id", Json()) == id;
            },
            timeout);
        if (!ack) {
            ADD_FAILURE() << "no CommandAck for id " << id << "\n" << log();
            return Json::object();
        }
        return Json::parse(ack->payload);
    }

    Json command(const Json& payload) {
        probe_.clear();
        probe_.publish(kPrefix + "Command", payload.dump());
        return ack_for(payload.at("id"));
    }

    std::optional<Json> status_where(const std::function<bool(const Json&)>& pred,
                                     std::chrono::milliseconds timeout = 10s) {
        auto m = probe_.wait_for(
            [&](const Received& r) {
                if (r.topic != kPrefix + "Status") return false;
                auto j = Json::parse(r.payload, nullptr, false);
                return !j.is_discarded() && pred(j);
            },
            timeout);
        if (!m) return std::nullopt;
        return Json::parse(m->payload);
    }

    // The tower's state after everything handled so far: the next Status published.
    Json fresh_status() {
        probe_.clear();
        auto s = status_where([](const Json&) { return true; });
        if (!s) ADD_FAILURE() << "no Status\n" << log();
        return s.value_or(Json::object());
    }

    void expect_mode(const std::string& mode, const Json& target) {
        EXPECT_TRUE(status_where([&](const Json& j) {
            return j.at("mode") == mode && j.at("target_heading") == target;
        })) << "no Status with mode "
            << mode << ", target " << target << "; now " << fresh_status().dump() << "\n"
            << log();
    }

    TempDir dir_{"fg-e2e-replay"};
    Mosquitto broker_;
    MqttProbe probe_;
    Process daemon_;
};

TEST_F(CommandReplayE2E, ACommandOlderThanTheMaxAgeIsRefusedAsExpiredAndChangesNothing) {
    start_daemon();
    const std::int64_t stale = unix_ms_now() - (kMaxAgeS + 30) * 1000;
    const Json ack = command({{"cmd", "point"}, {"heading", 200}, {"id", "old"}, {"ts", stale}});
    EXPECT_EQ(ack, Json({{"id", "old"}, {"ok", false}, {"error", "expired"}}));
    const Json s = fresh_status();
    EXPECT_EQ(s.at("mode"), "sweep") << s.dump();
    EXPECT_NE(log().find("refused: expired"), std::string::npos) << log();
    // A Command sent a moment ago runs.
    const std::int64_t recent = unix_ms_now() - 5000;
    EXPECT_EQ(command({{"cmd", "point"}, {"heading", 100}, {"id", "new"}, {"ts", recent}}),
              Json({{"id", "new"}, {"ok", true}}));
    expect_mode("point", 100.0);
}

TEST_F(CommandReplayE2E, AStaleCommandQueuedWhileTheTowerWasAwayIsRefusedWhenItReturns) {
    start_daemon();  // the persistent session and its subscription now exist
    stop_daemon();
    probe_.clear();
    const std::int64_t now = unix_ms_now();
    probe_.publish(
        kPrefix + "Command",
        Json({{"cmd", "init"}, {"id", "q-old"}, {"ts", now - (kMaxAgeS + 1) * 1000}}).dump());
    probe_.publish(kPrefix + "Command",
                   Json({{"cmd", "pause"}, {"id", "q-new"}, {"ts", now}}).dump());
    start_daemon();
    EXPECT_EQ(ack_for("q-old"), Json({{"id", "q-old"}, {"ok", false}, {"error", "expired"}}));
    EXPECT_EQ(ack_for("q-new"), Json({{"id", "q-new"}, {"ok", true}}));
    const Json s = fresh_status();
    EXPECT_EQ(s.at("mode"), "pause") << s.dump();
    EXPECT_EQ(s.at("homing").at("active"), false) << "the stale init ran: " << s.dump();
}

TEST_F(CommandReplayE2E, ARepeatedIdGetsTheFirstAnswerAndDoesNotRunAgain) {
    start_daemon();
    const Json point = {{"cmd", "point"}, {"heading", 100}, {"id", "p1"}};
    EXPECT_EQ(command(point), Json({{"id", "p1"}, {"ok", true}}));
    expect_mode("point", 100.0);
    EXPECT_EQ(command({{"cmd", "sweep"}, {"id", "s1"}}), Json({{"id", "s1"}, {"ok", true}}));
    expect_mode("sweep", nullptr);
    // The station saw no ack and resends p1: the same answer, and still sweeping.
    EXPECT_EQ(command(point), Json({{"id", "p1"}, {"ok", true}}));
    const Json s = fresh_status();
    EXPECT_EQ(s.at("mode"), "sweep") << "the repeated point ran again: " << s.dump();
    // A refusal is answered the same way again.
    const Json bad = {{"cmd", "point"}, {"heading", 400}, {"id", "p2"}};
    const Json first = command(bad);
    EXPECT_EQ(first.at("ok"), false);
    EXPECT_EQ(command(bad), first);
    EXPECT_NE(log().find("seen before: its first answer sent again, not run"), std::string::npos);
}

TEST_F(CommandReplayE2E, FiregimbalctlSendsTsWithEveryCommand) {
    start_daemon();
    const std::int64_t before = unix_ms_now();
    auto ctl =
        Process::spawn({bin_path("firegimbalctl"), "-c", ini(), "sweep"}, dir_.path() / "ctl.log");
    ASSERT_EQ(ctl.wait_exit(20s), 0) << read_file(dir_.path() / "ctl.log");
    const std::int64_t after = unix_ms_now();
    auto sent = probe_.wait_for(MqttProbe::on_topic(kPrefix + "Command"), 5s);
    ASSERT_TRUE(sent);
    const Json j = Json::parse(sent->payload);
    ASSERT_TRUE(j.contains("ts")) << sent->payload;
    EXPECT_GE(j.at("ts").get<std::int64_t>(), before) << sent->payload;
    EXPECT_LE(j.at("ts").get<std::int64_t>(), after) << sent->payload;
}

TEST_F(CommandReplayE2E, AnMqtt5BrokerDropsACtlCommandThatWaitedLongerThanItsExpiry) {
    configure(1, 0);  // ctl reads command_max_age_s = 1 from the config file
    // A station with a persistent session, away while the Commands are sent.
    MqttProbe away("fg-replay-away");
    away.set_clean_session(false);
    away.connect(broker_.uri());
    away.subscribe(kPrefix + "Command");
    away.disconnect();
    auto send = [&](const std::string& version, const std::string& cmd) {
        auto ctl = Process::spawn({bin_path("firegimbalctl"), "-c", ini(), "--mqtt-version",
                                   version, "--timeout", "0.2", cmd},
                                  dir_.path() / "ctl.log");
        EXPECT_EQ(ctl.wait_exit(20s), 75) << read_file(dir_.path() / "ctl.log");  // no tower
    };
    send("5", "capture");  // expires after 1 s
    // The broker's clock has to pass the expiry (it counts whole seconds).
    std::this_thread::sleep_for(2500ms);
    send("3.1.1", "pause");  // MQTT 3.1.1 has no expiry: it waits
    away.connect(broker_.uri());
    auto queued = away.wait_for(
        [](const Received& r) { return r.payload.find("\"pause\"") != std::string::npos; }, 10s);
    ASSERT_TRUE(queued) << "the message without expiry was not queued";
    // QoS 1 keeps the order: an unexpired capture would have arrived first.
    for (const auto& m : away.messages())
        EXPECT_EQ(m.payload.find("\"capture\""), std::string::npos) << m.payload;
}

TEST_F(CommandReplayE2E, AFreshControlCodeZeroAfterAPauseCommandResumesTheSweep) {
    start_daemon();
    EXPECT_EQ(command({{"cmd", "pause"}, {"id", "pa"}}), Json({{"id", "pa"}, {"ok", true}}));
    expect_mode("pause", nullptr);
    probe_.clear();
    probe_.publish(kPrefix + "ControlCode", "0");  // the value in force, but sent now
    expect_mode("sweep", nullptr);
}

TEST_F(CommandReplayE2E, AFreshTargetHdgWithTheSameHeadingPointsAgainAfterResumeAfter) {
    configure(kMaxAgeS, 1);  // back to the sweep 1 s after pointing
    start_daemon();
    probe_.publish(kPrefix + "ControlCode", "1");
    probe_.publish(kPrefix + "TargetHDG", "200");
    expect_mode("point", 200.0);
    ASSERT_TRUE(status_where([](const Json& j) { return j.at("mode") == "sweep"; }, 20s))
        << "resume_after did not return to the sweep\n"
        << log();
    probe_.clear();
    probe_.publish(kPrefix + "TargetHDG", "200");
    expect_mode("point", 200.0);
}

}  // namespace
}  // namespace fg::test
