// Black-box: the real `firegimbalctl` against the real `firegimbal --sim` and
// a real mosquitto. Each subcommand's exit code and output; broker, tower and
// credentials taken from the daemon's own config file or from flags.

#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <sstream>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

struct CtlRun {
    std::optional<int> exit_code;
    std::string output;  ///< stdout and stderr
};

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        v.push_back(l);
    return v;
}

class FiregimbalctlE2E : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("fg-e2e-ctl");
        broker_ = new Mosquitto();
        broker_->start();
        tower_ = new TowerUnderTest(dir_->path());
        tower_->config() = TowerConfig::simulated(tower_->storage(), broker_->uri())
                               .set("sim", "slew_deg_s", 360LL)
                               .set("sim", "accel_deg_s2", 1440LL)
                               .set("sim", "settle_ms", 50LL);
        MqttProbe probe;
        probe.connect(broker_->uri());
        probe.subscribe(topic("Status"));
        tower_->start();
        // Up, connected, and capturing: a Status with a saved frame.
        ASSERT_TRUE(wait_status(
            probe, [](const Json& j) { return j.at("counters").at("frames_saved") > 0; }, 30s))
            << tower_->log();
    }
    static void TearDownTestSuite() {
        delete tower_;
        delete broker_;
        delete dir_;
    }

    void SetUp() override {
        probe_.connect(broker_->uri());
        probe_.subscribe(topic("#"));
    }

    static std::string config() { return tower_->config_path().string(); }

    // Runs firegimbalctl with `args` to its end.
    CtlRun ctl(const std::vector<std::string>& args, std::chrono::milliseconds timeout = 20s) {
        const fs::path out = dir_->path() / ("ctl-" + std::to_string(++runs_) + ".log");
        std::vector<std::string> argv = {bin_path("firegimbalctl")};
        argv.insert(argv.end(), args.begin(), args.end());
        auto p = Process::spawn(argv, out);
        CtlRun r;
        r.exit_code = p.wait_exit(timeout);
        r.output = fs::exists(out) ? read_file(out) : "";
        return r;
    }

    void expect_mode(const std::string& mode, const Json& target) {
        auto s = wait_status(probe_, [&](const Json& j) {
            return j.at("mode") == mode && j.at("target_heading") == target;
        });
        EXPECT_TRUE(s) << "no Status with mode " << mode << " and target " << target;
    }

    static inline TempDir* dir_ = nullptr;
    static inline Mosquitto* broker_ = nullptr;
    static inline TowerUnderTest* tower_ = nullptr;
    static inline int runs_ = 0;
    MqttProbe probe_;
};

TEST_F(FiregimbalctlE2E, PointWaitsForTheAckAndTakesEffect) {
    const CtlRun r = ctl({"-c", config(), "point", "123.4"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "point: ok\n");
    expect_mode("point", 123.4);
    // The command went out as JSON with a fresh id, and the ack carried it back.
    auto cmd = probe_.wait_for(MqttProbe::on_topic(topic("Command")), 1s);
    ASSERT_TRUE(cmd);
    const Json j = Json::parse(cmd->payload);
    EXPECT_EQ(j.at("cmd"), "point");
    EXPECT_EQ(j.at("heading"), 123.4);
    const std::string id = j.at("id");
    auto ack = probe_.wait_for(MqttProbe::on_topic(topic("CommandAck")), 1s);
    ASSERT_TRUE(ack);
    EXPECT_EQ(Json::parse(ack->payload), Json({{"id", id}, {"ok", true}}));
}

TEST_F(FiregimbalctlE2E, RefusalExitsOneWithTheTowersReason) {
    const CtlRun r = ctl({"-c", config(), "point", "400"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("firegimbalctl: point refused by tower T01: heading 400"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("allowed a number of degrees in [0, 360)"), std::string::npos)
        << r.output;
}

TEST_F(FiregimbalctlE2E, NonNumericHeadingIsAUsageErrorAndSendsNothing) {
    const CtlRun r = ctl({"-c", config(), "point", "north"});
    EXPECT_EQ(r.exit_code, 64) << r.output;
    EXPECT_NE(r.output.find("'north' is not a number of degrees"), std::string::npos) << r.output;
    EXPECT_FALSE(probe_.wait_for(MqttProbe::on_topic(topic("Command")), 0ms));
}

TEST_F(FiregimbalctlE2E, PauseCaptureAndSweep) {
    CtlRun r = ctl({"-c", config(), "pause"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "pause: ok\n");
    expect_mode("pause", nullptr);
    r = ctl({"-c", config(), "capture"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output, "capture: ok\n");
    // Flags instead of the config file.
    r = ctl({"--broker", broker_->uri(), "--tower", "T01", "sweep"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    expect_mode("sweep", nullptr);
}

TEST_F(FiregimbalctlE2E, NoTowerAnsweringTimesOut) {
    const CtlRun r = ctl({"-c", config(), "--tower", "T99", "--timeout", "0.5", "sweep"});
    EXPECT_EQ(r.exit_code, 75) << r.output;
    EXPECT_NE(r.output.find("no CommandAck from tower T99 within 0.5 s"), std::string::npos)
        << r.output;
}

TEST_F(FiregimbalctlE2E, StatusOnceHumanReadableAndJson) {
    CtlRun r = ctl({"-c", config(), "status"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("tower T01 (firegimbal "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(", online, up "), std::string::npos) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("\nmode: +(sweep|point|pause)")))
        << r.output;
    EXPECT_NE(r.output.find("cameras:   NIR online, RGB online"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("frames_saved "), std::string::npos) << r.output;

    r = ctl({"-c", config(), "status", "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto l = lines(r.output);
    ASSERT_EQ(l.size(), 1u) << r.output;
    const Json j = Json::parse(l[0]);
    EXPECT_EQ(j.at("tower"), "T01");
    EXPECT_TRUE(j.contains("counters"));
}

TEST_F(FiregimbalctlE2E, StatusWatchPrintsEveryUpdate) {
    const CtlRun r = ctl({"-c", config(), "status", "--watch", "--json", "--count", "3"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto l = lines(r.output);
    ASSERT_EQ(l.size(), 3u) << r.output;
    for (const auto& line : l)
        EXPECT_EQ(Json::parse(line).at("tower"), "T01");
    // Uptime grows: these are successive updates, not one message thrice.
    EXPECT_LT(Json::parse(l[0]).at("uptime_s").get<double>(),
              Json::parse(l[2]).at("uptime_s").get<double>());
}

TEST_F(FiregimbalctlE2E, EventsOneLineEach) {
    CtlRun r = ctl({"-c", config(), "events", "--count", "3"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto l = lines(r.output);
    ASSERT_EQ(l.size(), 3u) << r.output;
    const std::regex line(
        R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z (RGB|NIR) heading \d+\.\d cycle \d+ )"
        R"((RGB|NIR)/\d+\.jxl 120x160 \d+ B)");
    for (const auto& s : l)
        EXPECT_TRUE(std::regex_match(s, line)) << s;

    r = ctl({"-c", config(), "events", "--json", "--count", "1"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(Json::parse(r.output).at("tower"), "T01");
}

TEST_F(FiregimbalctlE2E, EventsEndCleanlyOnSigint) {
    const fs::path out = dir_->path() / "ctl-follow.log";
    auto p = Process::spawn({bin_path("firegimbalctl"), "-c", config(), "events"}, out);
    // Following: once a line is out, the signal handling is in place.
    ASSERT_TRUE(wait_until([&] { return fs::exists(out) && !lines(read_file(out)).empty(); }, 20s));
    p.signal(SIGINT);
    EXPECT_EQ(p.wait_exit(10s), 0) << read_file(out);
}

TEST_F(FiregimbalctlE2E, ClearErrorsForBadUse) {
    CtlRun r = ctl({"--broker", "tcp://127.0.0.1:" + std::to_string(free_tcp_port()), "--timeout",
                    "2", "sweep"});
    EXPECT_EQ(r.exit_code, 69) << r.output;
    EXPECT_NE(r.output.find("cannot connect to broker tcp://127.0.0.1:"), std::string::npos)
        << r.output;

    r = ctl({"-c", (dir_->path() / "missing.ini").string(), "sweep"});
    EXPECT_EQ(r.exit_code, 78) << r.output;
    EXPECT_NE(r.output.find("missing.ini' cannot be read"), std::string::npos) << r.output;

    r = ctl({"-c", config(), "--password-file", (dir_->path() / "nope").string(), "sweep"});
    EXPECT_EQ(r.exit_code, 78) << r.output;
    EXPECT_NE(r.output.find("password file"), std::string::npos) << r.output;

    r = ctl({"-c", config(), "reboot"});
    EXPECT_EQ(r.exit_code, 64) << r.output;
    EXPECT_NE(r.output.find("unknown command 'reboot': allowed point HDG, sweep"),
              std::string::npos)
        << r.output;

    r = ctl({"sweep", "now"});
    EXPECT_EQ(r.exit_code, 64) << r.output;
    EXPECT_NE(r.output.find("sweep takes no argument"), std::string::npos) << r.output;

    r = ctl({"--help"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("point HDG"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fg::test
