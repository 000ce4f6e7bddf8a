// Black-box: stale, repeated and re-sent operator input against the real
// `firegimbal --sim` over a real mosquitto (issue 9 items 4 and 8).
//   - a Command whose `ts` is older than [mqtt] command_max_age_s is refused as
//     "expired", also when the broker queued it while the tower was away;
//   - a repeated Command `id` gets the first answer again and does not run again;
//   - firegimbalctl always sends `ts`, and on MQTT 5 an expiry the broker honours;
//   - a fresh ControlCode / TargetHDG with an unchanged value still acts.

#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

constexpr long long kMaxAgeS = 60;

std::int64_t unix_ms_now() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

class CommandReplayE2E : public TowerTest {
  protected:
    // One cycle at start, then (interval 1 h) only when control changes.
    void SetUp() override {
        TowerTest::SetUp();
        tower_.config().set("capture", "interval_s", 3600LL).cameras({"RGB"}, 160, 120);
        tower_.config().set("mqtt", "command_max_age_s", kMaxAgeS);
    }

    std::string ini() const { return tower_.config_path().string(); }
    std::string log() const { return tower_.log(); }

    void start_daemon() {
        probe_.clear();  // the next `online` is this start's
        tower_.start();
        ASSERT_TRUE(wait_online(probe_, 15s)) << log();
    }

    // The CommandAck carrying `id`, received from now on or already.
    Json ack_for(const Json& id, std::chrono::milliseconds timeout = 10s) {
        auto ack = wait_json(
            probe_, "CommandAck", [&](const Json& j) { return j.value("id", Json()) == id; },
            timeout);
        if (!ack) ADD_FAILURE() << "no CommandAck for id " << id << "\n" << log();
        return ack.value_or(Json::object());
    }

    Json command(const Json& payload) {
        probe_.clear();
        probe_.publish(topic("Command"), payload.dump());
        return ack_for(payload.at("id"));
    }

    void expect_mode(const std::string& mode, const Json& target) {
        EXPECT_TRUE(wait_status(probe_,
                                [&](const Json& j) {
                                    return j.at("mode") == mode && j.at("target_heading") == target;
                                }))
            << "no Status with mode " << mode << ", target " << target << "; now "
            << fresh_status().dump() << "\n"
            << log();
    }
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
    tower_.stop();
    probe_.clear();
    const std::int64_t now = unix_ms_now();
    probe_.publish(
        topic("Command"),
        Json({{"cmd", "init"}, {"id", "q-old"}, {"ts", now - (kMaxAgeS + 1) * 1000}}).dump());
    probe_.publish(topic("Command"), Json({{"cmd", "pause"}, {"id", "q-new"}, {"ts", now}}).dump());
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
    auto sent = probe_.wait_for(MqttProbe::on_topic(topic("Command")), 5s);
    ASSERT_TRUE(sent);
    const Json j = Json::parse(sent->payload);
    ASSERT_TRUE(j.contains("ts")) << sent->payload;
    EXPECT_GE(j.at("ts").get<std::int64_t>(), before) << sent->payload;
    EXPECT_LE(j.at("ts").get<std::int64_t>(), after) << sent->payload;
}

TEST_F(CommandReplayE2E, AnMqtt5BrokerDropsACtlCommandThatWaitedLongerThanItsExpiry) {
    // ctl reads command_max_age_s = 1 from the config file; no tower runs.
    tower_.config().set("mqtt", "command_max_age_s", 1LL);
    write_file(tower_.config_path(), tower_.config().ini());
    // A station with a persistent session, away while the Commands are sent.
    MqttProbe away("fg-replay-away");
    away.set_clean_session(false);
    away.connect(broker_.uri());
    away.subscribe(topic("Command"));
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
    probe_.publish(topic("ControlCode"), "0");  // the value in force, but sent now
    expect_mode("sweep", nullptr);
}

TEST_F(CommandReplayE2E, AFreshTargetHdgWithTheSameHeadingPointsAgainAfterResumeAfter) {
    tower_.config().set("sweep", "resume_after_s", 1LL);  // back to the sweep 1 s after pointing
    start_daemon();
    probe_.publish(topic("ControlCode"), "1");
    probe_.publish(topic("TargetHDG"), "200");
    expect_mode("point", 200.0);
    ASSERT_TRUE(wait_status(
        probe_, [](const Json& j) { return j.at("mode") == "sweep"; }, 20s))
        << "resume_after did not return to the sweep\n"
        << log();
    probe_.clear();
    probe_.publish(topic("TargetHDG"), "200");
    expect_mode("point", 200.0);
}

}  // namespace
}  // namespace fg::test
