// Black-box: `firegimbal --sim` with `[sim] control_fifo`: the in-process simulator takes
// the same fault-injection lines as firegimbal-sim --control (docs/simulator.md), so one
// process is enough for a serial-fault test. A real mosquitto; the daemon's real serial
// code on the simulator's pty.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class SimControlE2E : public TowerTest {
  protected:
    fs::path fifo() const { return dir_.path() / "sim-control"; }
    void control(const std::string& line) { std::ofstream(fifo()) << line << "\n"; }

    // A second subscriber that keeps every CamEvent (probe_ is cleared as tests wait).
    void connect_station() {
        station_.connect(broker_.uri());
        station_.subscribe(topic("CamEvent"));
    }

    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }

    MqttProbe station_;
};

bool has_fault(const Json& status, const std::string& fault) {
    const auto& f = status.at("health").at("faults");
    return std::find(f.begin(), f.end(), fault) != f.end();
}

TEST_F(SimControlE2E, TheInProcessSimulatorTakesFaultLinesFromItsControlFifo) {
    tower_.config().set("sim", "control_fifo", fifo().string());
    tower_.config().set("health", "clear_samples", 5LL);
    tower_.start(TowerUnderTest::Launch().quiet());
    ASSERT_TRUE(wait_status(
        probe_, [](const Json& s) { return s["serial_open"] == true; }, 20s))
        << tower_.log();
    ASSERT_TRUE(fs::is_fifo(fifo())) << tower_.log();

    // A line the simulator does not understand is named in the log and changes nothing.
    control("stall maybe");
    ASSERT_TRUE(tower_.log_shows("sim control 'stall maybe' not understood")) << tower_.log();

    control("stall on");
    const auto held = wait_status(
        probe_, [](const Json& s) { return has_fault(s, "stall"); }, 10s);
    ASSERT_TRUE(held) << tower_.log();
    EXPECT_EQ(held->at("capture_held"), "fault: stall");
    control("stall off");
    EXPECT_TRUE(wait_status(
        probe_, [](const Json& s) { return s["health"]["position_trusted"] == true; }, 10s))
        << tower_.log();

    // Wrong-baud noise: every telemetry line becomes 600 bytes of garbage, rejected and
    // counted; the link stays open.
    control("garble on");
    const auto noisy = wait_status(
        probe_, [](const Json& s) { return s["counters"]["telemetry_rejected"] >= 5; }, 20s);
    ASSERT_TRUE(noisy) << tower_.log();
    EXPECT_EQ((*noisy)["serial_open"], true);
    control("clear");
    probe_.clear();
    EXPECT_TRUE(wait_event(
        probe_, [](const Json&) { return true; }, 30s))
        << "capture did not go on after the faults cleared\n"
        << tower_.log();

    tower_.stop();
    EXPECT_FALSE(fs::exists(fifo())) << "the FIFO is removed at exit";
}

// [sim] start_heading_deg: the simulated gimbal stands there from its first line, so a
// daemon pointed there captures without a move (fg-bench-table's start-up figure).
TEST_F(SimControlE2E, TheSimulatedGimbalStartsAtItsConfiguredHeading) {
    tower_.config().set("sim", "start_heading_deg", 200.0);
    tower_.config().set("capture", "control_code", 1LL).set("capture", "target_heading", 200.0);
    tower_.start();
    // From 0 at the tests' 180 deg/s the gimbal could not be near 200 for over a second.
    const auto first = wait_status(
        probe_, [](const Json& s) { return s["telemetry"].is_object(); }, 20s);
    ASSERT_TRUE(first) << tower_.log();
    EXPECT_NEAR(first->at("telemetry").at("hdg").get<double>(), 200.0, 0.5) << *first;
    const auto event = wait_event(
        probe_, [](const Json&) { return true; }, 20s);
    ASSERT_TRUE(event) << tower_.log();
    EXPECT_NEAR(event->at("heading").get<double>(), 2000, 5) << *event;
    tower_.stop();
}

// The issue's "controller goes silent": no telemetry at all (cable cut, controller hung).
// Capture holds as telemetry_stale (nothing is taken at an unknown heading), the daemon
// stays connected and keeps publishing Status, capture resumes when lines come back, and
// every image saved before, during and after has its CamEvent.
TEST_F(SimControlE2E, ASilentControllerHoldsCaptureUntilTelemetryReturnsAndLosesNoImage) {
    tower_.config().set("sim", "control_fifo", fifo().string());
    tower_.config().set("health", "telemetry_stale_s", 0.5).set("health", "clear_samples", 3LL);
    connect_station();
    tower_.start(TowerUnderTest::Launch().quiet());
    ASSERT_TRUE(wait_event(
        probe_, [](const Json&) { return true; }, 30s))
        << tower_.log();

    control("silence on");
    const auto stale = wait_status(
        probe_, [](const Json& s) { return has_fault(s, "telemetry_stale"); }, 10s);
    ASSERT_TRUE(stale) << tower_.log();
    EXPECT_EQ(stale->at("capture_held"), "fault: telemetry_stale");
    EXPECT_EQ(stale->at("serial_open"), true) << "silence is not a closed port";
    // Held: once a Status shows the hold, no new CamEvent (a frame triggered just before
    // may still be announced before that Status).
    probe_.clear();
    ASSERT_TRUE(wait_status(probe_, [](const Json& s) { return has_fault(s, "telemetry_stale"); }));
    probe_.clear();
    EXPECT_FALSE(probe_.wait_for(MqttProbe::on_topic(topic("CamEvent")), 2s))
        << "captured with no telemetry\n"
        << tower_.log();

    control("silence off");
    EXPECT_TRUE(wait_status(
        probe_, [](const Json& s) { return s["health"]["position_trusted"] == true; }, 10s))
        << tower_.log();
    EXPECT_TRUE(wait_event(
        probe_, [](const Json&) { return true; }, 30s))
        << "capture did not resume after the silence\n"
        << tower_.log();

    // Nothing saved is lost: every image on disk now gets its CamEvent (the station,
    // unlike probe_, is never cleared).
    std::size_t files = 0;
    for (const auto& f : fs::recursive_directory_iterator(tower_.storage())) {
        if (f.path().extension() != ".jxl") continue;
        ++files;
        const auto rel = fs::relative(f.path(), tower_.storage()).string();
        EXPECT_TRUE(station_.wait_for(
            [&](const Received& r) {
                return r.topic == topic("CamEvent") &&
                       r.payload.find("\"file\":\"" + rel + "\"") != std::string::npos;
            },
            30s))
            << "saved but never announced: " << rel << "\n"
            << tower_.log();
    }
    EXPECT_GE(files, 2u);
    tower_.stop();
}

// The issue's "flood of lines far faster than the loop needs": the controller streams
// telemetry at 1000 lines/s (50 times the default). The lines are parsed whole (at most
// the few a full pty queue tears are rejected), capture goes on, a Command is still
// answered at once, and a point moves the gimbal there.
TEST_F(SimControlE2E, ATelemetryFloodIsReadWholeWhileCaptureAndCommandsGoOn) {
    tower_.config().set("sim", "telemetry_hz", 1000LL);
    tower_.start(TowerUnderTest::Launch().quiet());
    ASSERT_TRUE(wait_event(
        probe_, [](const Json&) { return true; }, 30s))
        << tower_.log();

    const auto ack = send_command(probe_, R"({"cmd":"point","heading":200,"id":"f1"})");
    ASSERT_TRUE(ack) << "no CommandAck during the flood\n" << tower_.log();
    EXPECT_EQ(Json::parse(ack->payload).at("ok"), true) << ack->payload;
    const auto there = wait_status(
        probe_,
        [](const Json& s) {
            return s["mode"] == "point" && s["telemetry"].is_object() &&
                   std::abs(s["telemetry"]["hdg"].get<double>() - 200.0) < 0.5;
        },
        20s);
    ASSERT_TRUE(there) << tower_.log();
    const auto lines = (*there)["counters"]["telemetry_lines"].get<long long>();
    const auto rejected = (*there)["counters"]["telemetry_rejected"].get<long long>();
    EXPECT_GE(lines, 1000) << "the flood did not reach the daemon";
    // A reader slower than the flood (a sanitizer build on a busy machine) lets the pty's
    // queue fill, and the simulator then loses bytes like a real UART: a torn line is
    // rejected whole. Lines merged or split by the reader itself would be far more.
    EXPECT_LE(rejected * 100, lines) << rejected << " of " << lines << " lines rejected";
}

}  // namespace
}  // namespace fg::test
