// Black-box: operator control of the real `firegimbal --sim` over a real
// mosquitto. Every Command takes effect and is acknowledged; every kind of bad
// payload (on Command, ControlCode and TargetHDG) changes nothing and says
// why; a retained Command is never run; retained ControlCode/TargetHDG are a
// standing order that a reconnect does not re-apply over a later command.

#include <gtest/gtest.h>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

class ControlE2E : public TowerTest {
  protected:
    ControlE2E()
        : TowerTest(Options{.broker = {.persistence = true, .extra_config = {}},
                            .connect_probe = true,
                            .dir_prefix = "fg-e2e-control"}) {}

    // One cycle at start, then (interval 1 h) only when control changes or a
    // capture is asked for: every cycle in the test is one the test caused.
    void SetUp() override {
        TowerTest::SetUp();
        tower_.config()
            .set("capture", "interval_s", 3600LL)
            .set("sim", "slew_deg_s", 360LL)
            .set("sim", "accel_deg_s2", 1440LL)
            .set("sim", "settle_ms", 50LL);
    }

    void start_daemon() {
        tower_.start();
        ASSERT_TRUE(wait_online(probe_, 15s)) << log();
    }

    std::string log() const { return tower_.log(); }

    // Sends `payload` on Command and returns the first CommandAck after it.
    Json command(const std::string& payload, bool retain = false) {
        auto ack = send_command(probe_, payload, retain);
        if (!ack) {
            ADD_FAILURE() << "no CommandAck for " << payload << "\n" << log();
            return Json::object();
        }
        EXPECT_FALSE(ack->retained);
        return Json::parse(ack->payload);
    }

    void expect_ok(const std::string& payload, const Json& id) {
        EXPECT_EQ(command(payload), Json({{"id", id}, {"ok", true}})) << payload;
    }

    void expect_mode(const std::string& mode, const Json& target) {
        auto s = wait_status(probe_, [&](const Json& j) {
            return j.at("mode") == mode && j.at("target_heading") == target;
        });
        EXPECT_TRUE(s) << "no Status with mode " << mode << ", target " << target << "; now "
                       << fresh_status().dump() << "\n"
                       << log();
    }
};

TEST_F(ControlE2E, EveryCommandTakesEffectAndIsAcknowledged) {
    start_daemon();
    expect_ok(R"({"cmd":"point","heading":200,"id":"p1"})", "p1");
    expect_mode("point", 200.0);
    // Both cameras capture at the new heading (degrees x 10).
    for (const char* cam : {"RGB", "NIR"}) {
        ASSERT_TRUE(wait_event(
            probe_,
            [&](const Json& e) { return e.at("camera") == cam && e.at("heading") == 2000; }))
            << cam << "\n"
            << log();
    }
    const auto pointed = wait_event(probe_, [](const Json& e) { return e.at("heading") == 2000; });
    ASSERT_TRUE(pointed);
    const std::uint64_t cycle = pointed->at("cycle");

    expect_ok(R"({"cmd":"pause","id":3})", 3);
    expect_mode("pause", nullptr);
    // Paused with a one-hour interval: only `capture` can start cycle + 1.
    EXPECT_FALSE(wait_event(
        probe_, [&](const Json& e) { return e.at("cycle") > cycle; }, 0ms));
    expect_ok(R"({"cmd":"capture","id":"c1"})", "c1");
    const auto captured = wait_event(probe_, [&](const Json& e) { return e.at("cycle") > cycle; });
    ASSERT_TRUE(captured) << log();
    EXPECT_EQ(captured->at("cycle"), cycle + 1);
    expect_mode("pause", nullptr);

    // No id: the ack's id is null.
    EXPECT_EQ(command(R"({"cmd":"sweep"})"), Json({{"id", nullptr}, {"ok", true}}));
    expect_mode("sweep", nullptr);

    // init (the endstop search, issue 5): pauses capture while it runs, and
    // what cannot run meanwhile is refused through the same execute().
    expect_ok(R"({"cmd":"init","id":"h1"})", "h1");
    expect_mode("pause", nullptr);
    EXPECT_EQ(
        command(R"({"cmd":"capture","id":"c2"})"),
        Json({{"id", "c2"}, {"ok", false}, {"error", "homing in progress: capture after it"}}));
    EXPECT_EQ(command(R"({"cmd":"init","id":"h2"})"),
              Json({{"id", "h2"}, {"ok", false}, {"error", "homing is already running"}}));
}

struct BadCommand {
    std::string what;
    std::string payload;
    Json id;
    std::string error_part;
};

TEST_F(ControlE2E, EveryKindOfBadCommandChangesNothingAndSaysWhy) {
    start_daemon();
    expect_ok(R"({"cmd":"point","heading":123.4,"id":"setup"})", "setup");
    expect_mode("point", 123.4);
    const std::vector<BadCommand> bad = {
        {"wrong type", R"({"cmd":"point","heading":"90","id":"t1"})", "t1",
         "Command: \"heading\" must be a number of degrees in [0, 360), e.g. 123.4 (got string)"},
        {"out of range", R"({"cmd":"point","heading":360,"id":"t2"})", "t2",
         "allowed a number of degrees in [0, 360)"},
        {"negative", R"({"cmd":"point","heading":-0.5,"id":"t3"})", "t3",
         "allowed a number of degrees in [0, 360)"},
        {"NaN", R"({"cmd":"point","heading":NaN,"id":"t4"})", nullptr,
         "NaN and Infinity are not JSON numbers"},
        {"overflow", R"({"cmd":"point","heading":1e400,"id":"t5"})", nullptr, "number overflow"},
        {"missing field", R"({"cmd":"point","id":"t6"})", "t6", "point needs \"heading\""},
        {"missing cmd", R"({"id":"t7"})", "t7",
         "missing field \"cmd\"; allowed: point, sweep, pause, capture, init"},
        {"unknown command", R"({"cmd":"reboot","id":"t8"})", "t8",
         "unknown cmd \"reboot\"; allowed: point, sweep, pause, capture, init"},
        {"unknown field", R"({"cmd":"sweep","speed":3,"id":"t9"})", "t9",
         "unknown field \"speed\" for cmd \"sweep\"; allowed fields: cmd, id"},
        {"duplicate field", R"({"cmd":"sweep","cmd":"pause","id":"t10"})", nullptr,
         "field \"cmd\" appears more than once"},
        {"bad id", R"({"cmd":"sweep","id":[1]})", nullptr, "\"id\" must be a string"},
        {"not an object", R"(["sweep"])", nullptr, "payload must be a JSON object"},
        {"not JSON", "sweep", nullptr, "payload is not valid JSON"},
        {"empty", "", nullptr, "payload is empty"},
        {"oversized", R"({"cmd":"sweep","id":"big","pad":")" + std::string(5000, 'x') + "\"}",
         nullptr, "payload is too long (5035 bytes); allowed: at most 4096 bytes"},
        {"invalid UTF-8", "{\"cmd\":\"sw\xC3\x28\",\"id\":\"t11\"}", nullptr,
         "payload is not valid UTF-8 (byte 10)"},
    };
    for (const auto& b : bad) {
        const Json ack = command(b.payload);
        EXPECT_EQ(ack.value("ok", true), false) << b.what;
        EXPECT_EQ(ack.value("id", Json("absent")), b.id) << b.what;
        const std::string error = ack.value("error", "");
        EXPECT_NE(error.find(b.error_part), std::string::npos) << b.what << ": " << error;
    }
    const Json after = fresh_status();
    EXPECT_EQ(after.at("mode"), "point");
    EXPECT_EQ(after.at("target_heading"), 123.4);
}

TEST_F(ControlE2E, BadControlCodeAndTargetHdgChangeNothingAndStatusSaysWhy) {
    start_daemon();
    expect_ok(R"({"cmd":"point","heading":123.4,"id":"setup"})", "setup");
    expect_mode("point", 123.4);
    struct Bad {
        std::string leaf, payload, error_part;
    };
    const std::vector<Bad> bad = {
        {"ControlCode", "2", "ControlCode: payload \"2\" is not a control code"},
        {"ControlCode", "", "ControlCode: payload \"\" is empty"},
        {"ControlCode", "1.0", "ControlCode: payload \"1.0\" is not a control code"},
        {"ControlCode", "one", "ControlCode: payload \"one\" is not a control code"},
        {"TargetHDG", "NaN", "TargetHDG: payload \"NaN\" is not a decimal number"},
        {"TargetHDG", "360", "TargetHDG: payload \"360\" is out of range"},
        {"TargetHDG", "-1", "TargetHDG: payload \"-1\" is not a decimal number"},
        {"TargetHDG", "1e2", "TargetHDG: payload \"1e2\" is not a decimal number"},
        {"TargetHDG", "12\xff", "TargetHDG: payload \"12\\xFF\" is not valid UTF-8"},
        {"TargetHDG", std::string(100, '1'), "is too long (100 bytes, at most 64)"},
    };
    for (const auto& [leaf, payload, error_part] : bad) {
        probe_.clear();
        probe_.publish(topic(leaf), payload);
        auto s = wait_status(probe_, [&](const Json& j) {
            return j.at("last_error").is_string() &&
                   j.at("last_error").get<std::string>().find(error_part) != std::string::npos;
        });
        ASSERT_TRUE(s) << leaf << " = " << payload << ": no Status saying " << error_part
                       << "; now " << fresh_status().dump() << "\n"
                       << log();
        const std::string error = s->at("last_error");
        EXPECT_NE(error.find("; allowed: "), std::string::npos) << error;
        EXPECT_EQ(s->at("mode"), "point") << leaf << " = " << payload;
        EXPECT_EQ(s->at("target_heading"), 123.4) << leaf << " = " << payload;
    }
    // The plain topics still work: desired state, applied once.
    probe_.publish(topic("TargetHDG"), "45.5");
    expect_mode("point", 45.5);
    probe_.publish(topic("ControlCode"), "0");
    expect_mode("sweep", nullptr);
}

TEST_F(ControlE2E, RetainedCommandIsNeverRunAndRetainedControlIsNotReappliedOnReconnect) {
    // Standing orders and a retained one-shot command, all there before the tower.
    probe_.publish(topic("TargetHDG"), "45", 1, true);
    probe_.publish(topic("ControlCode"), "1", 1, true);
    probe_.publish(topic("Command"), R"({"cmd":"point","heading":300,"id":"r1"})", 1, true);
    start_daemon();
    auto refusal = probe_.wait_for(
        [](const Received& r) {
            return r.topic == topic("CommandAck") && r.payload.find("\"r1\"") != std::string::npos;
        },
        10s);
    ASSERT_TRUE(refusal) << log();
    const Json ack = Json::parse(refusal->payload);
    EXPECT_EQ(ack.at("ok"), false);
    EXPECT_NE(ack.at("error").get<std::string>().find("refused a retained point"),
              std::string::npos)
        << ack;
    expect_mode("point", 45.0);  // the standing order, not the retained command
    // The refusal is counted in Status.
    EXPECT_TRUE(wait_status(probe_, [](const Json& j) {
        return j.at("counters").at("commands_refused").get<int>() >= 1;
    })) << fresh_status().dump();

    expect_ok(R"({"cmd":"sweep","id":"s1"})", "s1");
    expect_mode("sweep", nullptr);

    // The broker restarts (keeping its retained messages): the tower reconnects
    // and is sent the retained ControlCode, TargetHDG and Command again.
    broker_.stop();
    broker_.start();
    MqttProbe station;
    station.connect(broker_.uri());
    station.subscribe(topic("#"));
    // A live (not retained) Status: the tower is back.
    ASSERT_TRUE(station.wait_for(
        [](const Received& r) { return r.topic == topic("Status") && !r.retained; }, 20s))
        << log();
    // Any ack of the retained command is a refusal again (whether the broker
    // resends it depends on the session; it must never run).
    if (auto again = station.wait_for(
            [](const Received& r) {
                return r.topic == topic("CommandAck") &&
                       r.payload.find("\"r1\"") != std::string::npos;
            },
            3s)) {
        EXPECT_EQ(Json::parse(again->payload).at("ok"), false);
    }
    // Two more Status publishes (1 s apart): the redelivered messages are handled by then.
    for (int i = 0; i < 2; ++i) {
        station.clear();
        auto s = station.wait_for(MqttProbe::on_topic(topic("Status")), 5s);
        ASSERT_TRUE(s);
        EXPECT_EQ(Json::parse(s->payload).at("mode"), "sweep") << s->payload;
    }
}

}  // namespace
}  // namespace fg::test
