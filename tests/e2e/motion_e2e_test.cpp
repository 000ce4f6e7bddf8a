// Black-box: firegimbal against firegimbal-sim over a real pty (the simulator as its own
// process, faults injected through its --control FIFO) and a real mosquitto.
//   - `--init` sends the homing sequence in order, with the wait, before any capture;
//   - a `headings` sweep visits every listed heading in order and the CamEvents carry them;
//   - an injected stall and an injected deviation pause capture and show in Status, and
//     capture resumes once the fault clears.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <tuple>

#include "io/unique_fd.hpp"
#include "tests/support/output_reader.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// The daemon without --sim, on firegimbal-sim's pty, one simulated camera.
class MotionE2E : public TowerTest {
  protected:
    fs::path tty() const { return dir_.path() / "ttySIM"; }
    fs::path fifo() const { return dir_.path() / "sim-control"; }
    fs::path sim_log() const { return dir_.path() / "sim.log"; }

    void start_sim() {
        sim_ = Process::spawn(
            {bin_path("firegimbal-sim"), "--link", tty().string(), "--control", fifo().string(),
             "--telemetry-hz", "50", "--slew", "360", "--accel", "3600", "--settle-ms", "50"},
            sim_log());
        ASSERT_TRUE(wait_until([&] { return fs::is_symlink(tty()) && fs::exists(fifo()); }, 10s));
    }

    // `extra` adds sections of its own ([sweep], [homing], [health]).
    void start_daemon(const std::function<void(TowerConfig&)>& extra,
                      const std::vector<std::string>& flags = {},
                      std::optional<Process::Stdio> console = std::nullopt) {
        TowerConfig& c = tower_.config();
        c.remove_section("sim").remove("mqtt", "reconnect_max_s");
        c.set("serial", "device", tty().string()).set("capture", "trigger_spacing_ms", 0LL);
        c.cameras({"RGB"}, 64, 48).set("camera.RGB", "backend", "sim");
        extra(c);
        auto launch = TowerUnderTest::Launch().no_sim().quiet().with(flags);
        if (console) launch.on(*console);
        tower_.start(launch);
    }

    void control(const std::string& line) { std::ofstream(fifo()) << line << "\n"; }

    // Waits until `n` CamEvents have arrived since the last clear(). (The predicate runs
    // under the probe's lock, once per message: count, never call messages() there.)
    bool wait_events(std::size_t n, std::chrono::milliseconds timeout) {
        std::size_t seen = 0;
        return probe_
            .wait_for(
                [&](const Received& r) {
                    if (r.topic == topic("CamEvent")) ++seen;
                    return seen >= n;
                },
                timeout)
            .has_value();
    }

    std::string logs() const { return tower_.log() + "\n--- sim ---\n" + read_file(sim_log()); }

    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }

    Process sim_;
};

// Command lines the simulator logged, in order ("command 'kd10'" -> "kd10").
std::vector<std::string> sim_commands(const std::string& log) {
    std::vector<std::string> v;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
        const auto at = line.find("command '");
        if (at == std::string::npos) continue;
        const auto start = at + 9;
        v.push_back(line.substr(start, line.find('\'', start) - start));
    }
    return v;
}

TEST_F(MotionE2E, InitHomesFirstThenAHeadingsSweepVisitsEveryHeadingInOrder) {
    start_sim();
    start_daemon(
        [](TowerConfig& c) {
            c.set("sweep", "plan", "headings").set("sweep", "headings", "10, 100, 190");
            c.set("homing", "wait_s", 1LL);
        },
        {"--init"});
    auto homing = wait_status(
        probe_,
        [](const auto& j) {
            return j.at("homing").at("active") == true && j.at("homing").at("step") == "q";
        },
        15s);
    ASSERT_TRUE(homing) << logs();
    EXPECT_EQ(homing->at("capture_held"), "homing");
    EXPECT_FALSE(homing->at("homing").at("wait_until").is_null());

    // Two rounds of the plan: 10, 100, 190, 10, 100, 190.
    std::vector<int> want = {100, 1000, 1900, 100, 1000, 1900};
    ASSERT_TRUE(wait_events(want.size(), 60s)) << logs();
    const auto ev = events(probe_);
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(ev[i].at("heading"), want[i]) << i;
        EXPECT_EQ(ev[i].at("camera"), "RGB");
    }
    const auto cmds = sim_commands(read_file(sim_log()));
    ASSERT_GE(cmds.size(), 8u) << logs();
    const std::vector<std::string> first = {"r", "e", "q", "y", "ud56", "kd10", "kd100", "kd190"};
    EXPECT_EQ(std::vector<std::string>(cmds.begin(), cmds.begin() + 8), first) << logs();
    const std::string daemon_log = tower_.log();
    EXPECT_NE(daemon_log.find("homing: waiting 1 s"), std::string::npos) << daemon_log;
    EXPECT_NE(daemon_log.find("homing: done"), std::string::npos);
    auto s = wait_status(
        probe_, [](const auto& j) { return j.at("homing").at("result") == "done"; }, 5s);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->at("sweep").at("plan"), "headings");
    EXPECT_EQ(s->at("sweep").at("stops"), 3);
    EXPECT_TRUE(s->at("capture_held").is_null());
}

TEST_F(MotionE2E, InjectedStallAndDeviationPauseCaptureAndShowInStatus) {
    start_sim();
    start_daemon([](TowerConfig& c) {
        c.set("sweep", "plan", "headings").set("sweep", "headings", "0, 60, 120");
        c.set("health", "clear_samples", 5LL);
    });
    ASSERT_TRUE(wait_events(2, 30s)) << logs();

    for (const auto& [on, off, fault] :
         {std::tuple{"stall on", "stall off", "stall"},
          std::tuple{"deviation on", "deviation off", "deviation"}}) {
        control(on);
        auto held = wait_status(
            probe_,
            [&](const auto& j) {
                const auto& f = j.at("health").at("faults");
                return std::find(f.begin(), f.end(), fault) != f.end();
            },
            10s);
        ASSERT_TRUE(held) << fault << "\n" << logs();
        EXPECT_EQ(held->at("health").at("position_trusted"), false);
        EXPECT_EQ(held->at("capture_held"), std::string("fault: ") + fault);
        EXPECT_NE(held->at("health").at("last_fault").get<std::string>().find(fault),
                  std::string::npos);
        // No CamEvent while held. (A frame triggered just before the hold may still be
        // announced: skip what arrives before the next Status that shows the fault.)
        probe_.clear();
        ASSERT_TRUE(wait_status(
            probe_, [](const auto& j) { return j.at("health").at("position_trusted") == false; },
            5s));
        probe_.clear();
        EXPECT_FALSE(probe_.wait_for(MqttProbe::on_topic(topic("CamEvent")), 2s))
            << "captured while " << fault << " was active";

        control(off);
        auto trusted = wait_status(
            probe_, [](const auto& j) { return j.at("health").at("position_trusted") == true; },
            10s);
        ASSERT_TRUE(trusted) << logs();
        EXPECT_TRUE(trusted->at("capture_held").is_null());
        ASSERT_TRUE(wait_events(1, 20s)) << "capture did not resume after " << fault << "\n"
                                         << logs();
    }
    const std::string daemon_log = tower_.log();
    EXPECT_NE(daemon_log.find("motor fault stall: stall detected"), std::string::npos);
    EXPECT_NE(daemon_log.find("motor fault deviation"), std::string::npos);
    EXPECT_NE(daemon_log.find("position trusted again"), std::string::npos);
}

// Issue 9 items 5, 11 and 14: wrong-baud noise is counted, a Command that needs the
// serial port while it is closed fails with the reason, and serial_reopens counts
// reopens (it used to count closes).
TEST_F(MotionE2E, SerialNoiseClosedPortAndReopenShowInStatusAndAcks) {
    start_sim();
    start_daemon([](TowerConfig&) {});
    ASSERT_TRUE(wait_status(
        probe_, [](const Json& s) { return s["serial_open"] == true; }, 20s))
        << logs();
    control("garble on");  // 600-byte noise lines instead of telemetry
    ASSERT_TRUE(wait_status(
        probe_, [](const Json& s) { return s["counters"]["telemetry_rejected"] >= 5; }, 20s))
        << logs();
    control("garble off");

    sim_.signal(SIGKILL);
    fs::remove(tty());  // the dangling link's pts number may go to another pty at once
    probe_.clear();
    const auto closed = wait_status(
        probe_, [](const Json& s) { return s["serial_open"] == false; }, 20s);
    ASSERT_TRUE(closed) << logs();
    EXPECT_EQ((*closed)["counters"]["serial_reopens"], 0) << "a close is not a reopen";
    const auto ack = send_command(probe_, R"({"cmd":"init","id":"h1"})");
    ASSERT_TRUE(ack) << logs();
    const auto a = Json::parse(ack->payload);
    EXPECT_EQ(a["id"], "h1");
    EXPECT_EQ(a["ok"], false) << ack->payload;
    EXPECT_NE(a.value("error", "").find("not sent"), std::string::npos) << ack->payload;
    const auto failed = wait_status(
        probe_,
        [](const Json& s) {
            return s["homing"]["result"] == "failed" &&
                   s["counters"]["serial_commands_dropped"] >= 1 && s["capture_held"] != "homing";
        },
        20s);
    EXPECT_TRUE(failed) << logs();

    start_sim();
    const auto back = wait_status(
        probe_,
        [](const Json& s) {
            return s["serial_open"] == true && s["counters"]["serial_reopens"] == 1;
        },
        30s);
    EXPECT_TRUE(back) << logs();
}

// Issue 9 item 5, on the console: `raw` while the serial port is closed answers with
// the reason and sends nothing (it used to vanish), and the drop is counted.
TEST_F(MotionE2E, ConsoleRawWhileThePortIsClosedAnswersWhyAndIsCounted) {
    int in[2];
    int out[2];
    ASSERT_EQ(::pipe2(in, O_CLOEXEC), 0);
    ASSERT_EQ(::pipe2(out, O_CLOEXEC), 0);
    UniqueFd in_read(in[0]), in_write(in[1]), out_read(out[0]), out_write(out[1]);
    start_sim();
    start_daemon([](TowerConfig&) {}, {}, Process::Stdio{in_read.get(), out_write.get()});
    in_read.reset();
    out_write.reset();
    OutputReader answers(out_read.get());
    ASSERT_TRUE(wait_status(
        probe_, [](const Json& s) { return s["serial_open"] == true; }, 20s))
        << logs();
    ASSERT_TRUE(type_line(in_write.get(), "raw p"));
    ASSERT_TRUE(answers.wait_for("ok: raw", 15s)) << answers.seen() << logs();

    sim_.signal(SIGKILL);
    fs::remove(tty());
    probe_.clear();
    const auto closed = wait_status(
        probe_, [](const Json& s) { return s["serial_open"] == false; }, 20s);
    ASSERT_TRUE(closed) << logs();
    const int dropped_before = (*closed)["counters"]["serial_commands_dropped"];

    ASSERT_TRUE(type_line(in_write.get(), "raw p"));
    ASSERT_TRUE(answers.wait_for("error: raw: serial " + tty().string() + " closed", 15s))
        << answers.seen() << logs();
    ASSERT_TRUE(answers.wait_for("'p' not sent", 5s)) << answers.seen();
    EXPECT_TRUE(wait_status(
        probe_,
        [&](const Json& s) {
            return s["counters"]["serial_commands_dropped"] == dropped_before + 1;
        },
        20s))
        << logs();
    EXPECT_TRUE(tower_.process().running());
}

}  // namespace
}  // namespace fg::test
