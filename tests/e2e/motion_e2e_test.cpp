// Black-box: firegimbal against firegimbal-sim over a real pty (the simulator as its own
// process, faults injected through its --control FIFO) and a real mosquitto.
//   - `--init` sends the homing sequence in order, with the wait, before any capture;
//   - a `headings` sweep visits every listed heading in order and the CamEvents carry them;
//   - an injected stall and an injected deviation pause capture and show in Status, and
//     capture resumes once the fault clears.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kPrefix = "GGS/FWT/T01/";

class MotionE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        probe_.connect(broker_.uri());
        probe_.subscribe(kPrefix + "#");
    }

    fs::path tty() const { return dir_.path() / "ttySIM"; }
    fs::path fifo() const { return dir_.path() / "sim-control"; }
    fs::path sim_log() const { return dir_.path() / "sim.log"; }
    fs::path log() const { return dir_.path() / "firegimbal.log"; }

    void start_sim() {
        sim_ = Process::spawn(
            {bin_path("firegimbal-sim"), "--link", tty().string(), "--control", fifo().string(),
             "--telemetry-hz", "50", "--slew", "360", "--accel", "3600", "--settle-ms", "50"},
            sim_log());
        ASSERT_TRUE(wait_until([&] { return fs::is_symlink(tty()) && fs::exists(fifo()); }, 10s));
    }

    void start_daemon(const std::string& extra_config, const std::vector<std::string>& flags = {}) {
        std::ostringstream c;
        c << "[tower]\nname = T01\n[serial]\ndevice = " << tty().string() << "\n"
          << "[capture]\ninterval_s = 0\nsettle_frames = 0\ntrigger_spacing_ms = 0\n"
          << "[storage]\nroot = " << (dir_.path() / "images").string() << "\n"
          << "[mqtt]\nuri = " << broker_.uri() << "\nstatus_interval_s = 1\n"
          << "[camera.RGB]\nbackend = sim\nwidth = 64\nheight = 48\n"
          << extra_config;
        write_file(dir_.path() / "firegimbal.ini", c.str());
        std::vector<std::string> argv = {bin_path("firegimbal"), "-c",
                                         (dir_.path() / "firegimbal.ini").string()};
        argv.insert(argv.end(), flags.begin(), flags.end());
        daemon_ = Process::spawn(argv, log());
    }

    void control(const std::string& line) { std::ofstream(fifo()) << line << "\n"; }

    std::optional<nlohmann::json> wait_status(const std::function<bool(const nlohmann::json&)>& p,
                                              std::chrono::milliseconds timeout) {
        auto m = probe_.wait_for(
            [&](const Received& r) {
                if (r.topic != kPrefix + "Status") return false;
                const auto j = nlohmann::json::parse(r.payload, nullptr, false);
                return !j.is_discarded() && p(j);
            },
            timeout);
        if (!m) return std::nullopt;
        return nlohmann::json::parse(m->payload);
    }

    std::vector<nlohmann::json> events() const {
        std::vector<nlohmann::json> v;
        for (const auto& r : probe_.messages())
            if (r.topic == kPrefix + "CamEvent") v.push_back(nlohmann::json::parse(r.payload));
        return v;
    }

    // Waits until `n` CamEvents have arrived since the last clear(). (The predicate runs
    // under the probe's lock, once per message: count, never call messages() there.)
    bool wait_events(std::size_t n, std::chrono::milliseconds timeout) {
        std::size_t seen = 0;
        return probe_
            .wait_for(
                [&](const Received& r) {
                    if (r.topic == kPrefix + "CamEvent") ++seen;
                    return seen >= n;
                },
                timeout)
            .has_value();
    }

    std::string logs() const { return read_file(log()) + "\n--- sim ---\n" + read_file(sim_log()); }

    void TearDown() override {
        if (daemon_.running()) {
            daemon_.signal(SIGTERM);
            EXPECT_EQ(daemon_.wait_exit(20s), 0);
        }
    }

    TempDir dir_{"fg-motion"};
    Mosquitto broker_;
    MqttProbe probe_;
    Process sim_;
    Process daemon_;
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
    start_daemon("[sweep]\nplan = headings\nheadings = 10, 100, 190\n[homing]\nwait_s = 1\n",
                 {"--init"});
    auto homing = wait_status(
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
    const auto ev = events();
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(ev[i].at("heading"), want[i]) << i;
        EXPECT_EQ(ev[i].at("camera"), "RGB");
    }
    const auto cmds = sim_commands(read_file(sim_log()));
    ASSERT_GE(cmds.size(), 8u) << logs();
    const std::vector<std::string> first = {"r", "e", "q", "y", "ud56", "kd10", "kd100", "kd190"};
    EXPECT_EQ(std::vector<std::string>(cmds.begin(), cmds.begin() + 8), first) << logs();
    const std::string daemon_log = read_file(log());
    EXPECT_NE(daemon_log.find("homing: waiting 1 s"), std::string::npos) << daemon_log;
    EXPECT_NE(daemon_log.find("homing: done"), std::string::npos);
    auto s = wait_status([](const auto& j) { return j.at("homing").at("result") == "done"; }, 5s);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->at("sweep").at("plan"), "headings");
    EXPECT_EQ(s->at("sweep").at("stops"), 3);
    EXPECT_TRUE(s->at("capture_held").is_null());
}

TEST_F(MotionE2E, InjectedStallAndDeviationPauseCaptureAndShowInStatus) {
    start_sim();
    start_daemon("[sweep]\nplan = headings\nheadings = 0, 60, 120\n[health]\nclear_samples = 5\n");
    ASSERT_TRUE(wait_events(2, 30s)) << logs();

    for (const auto& [on, off, fault] :
         {std::tuple{"stall on", "stall off", "stall"},
          std::tuple{"deviation on", "deviation off", "deviation"}}) {
        control(on);
        auto held = wait_status(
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
            [](const auto& j) { return j.at("health").at("position_trusted") == false; }, 5s));
        probe_.clear();
        EXPECT_FALSE(probe_.wait_for(MqttProbe::on_topic(kPrefix + "CamEvent"), 2s))
            << "captured while " << fault << " was active";

        control(off);
        auto trusted = wait_status(
            [](const auto& j) { return j.at("health").at("position_trusted") == true; }, 10s);
        ASSERT_TRUE(trusted) << logs();
        EXPECT_TRUE(trusted->at("capture_held").is_null());
        ASSERT_TRUE(wait_events(1, 20s)) << "capture did not resume after " << fault << "\n"
                                         << logs();
    }
    const std::string daemon_log = read_file(log());
    EXPECT_NE(daemon_log.find("motor fault stall: stall detected"), std::string::npos);
    EXPECT_NE(daemon_log.find("motor fault deviation"), std::string::npos);
    EXPECT_NE(daemon_log.find("position trusted again"), std::string::npos);
}

}  // namespace
}  // namespace fg::test
