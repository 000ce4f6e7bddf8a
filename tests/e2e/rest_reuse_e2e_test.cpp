// Black-box: rest reuse ([motion] reuse_rest, docs/capture-cycle.md) with firegimbal
// against firegimbal-sim over a real pty and a real mosquitto, cycles back to back:
//   - pointed and still, the daemon sends one kd and then captures cycle after cycle
//     without sending it again; after a move (a new target, then the old one again)
//     it stops the gimbal once at each;
//   - with reuse_rest = false every cycle sends its kd (DESIGN.md 2.4 as written);
//   - a still line up to rest_line_max_age_ms old starts the next cycle at once, so
//     cycles come closer together than the lines; with 0 each waits for a line.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "tests/support/output_reader.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class RestReuseE2E : public TowerTest {
  protected:
    fs::path tty() const { return dir_.path() / "ttySIM"; }
    fs::path sim_log() const { return dir_.path() / "sim.log"; }

    // The simulator at the telemetry rate of the tower's controller (20 lines/s).
    void start_sim() {
        sim_ =
            Process::spawn({bin_path("firegimbal-sim"), "--link", tty().string(), "--telemetry-hz",
                            "20", "--slew", "360", "--accel", "3600", "--settle-ms", "50"},
                           sim_log());
        ASSERT_TRUE(wait_until([&] { return fs::is_symlink(tty()); }, 10s));
    }

    // One small sim camera, pointed at 118 from the start, cycles back to back.
    void start_daemon(bool reuse_rest, int rest_line_max_age_ms = 100) {
        TowerConfig& c = tower_.config();
        c.set("motion", "rest_line_max_age_ms", static_cast<long long>(rest_line_max_age_ms));
        c.remove_section("sim").remove("mqtt", "reconnect_max_s");
        c.set("serial", "device", tty().string()).set("capture", "trigger_spacing_ms", 0LL);
        c.set("capture", "control_code", 1LL).set("capture", "target_heading", 118LL);
        c.set("motion", "reuse_rest", reuse_rest ? "true" : "false");
        c.cameras({"RGB"}, 64, 48).set("camera.RGB", "backend", "sim");
        tower_.start(TowerUnderTest::Launch().no_sim().quiet());
        ASSERT_TRUE(wait_online(probe_, 15s)) << logs();
    }

    // Waits for `n` CamEvents at `tenths` (heading x 10) since the last clear().
    bool wait_events_at(int tenths, std::size_t n, std::chrono::milliseconds timeout) {
        std::size_t seen = 0;
        return probe_
            .wait_for(
                [&](const Received& r) {
                    if (r.topic != topic("CamEvent")) return false;
                    const auto j = json_of(r);
                    if (j && j->value("heading", -1) == tenths) ++seen;
                    return seen >= n;
                },
                timeout)
            .has_value();
    }

    // The median time between consecutive CamEvents' capture times at `tenths`, in ms
    // (a median: a line handled late under load makes one short gap, not many).
    long long median_gap_at(int tenths) const {
        std::vector<long long> times, gaps;
        for (const auto& e : events(probe_))
            if (e.value("heading", -1) == tenths)
                times.push_back(e.at("timestamp").get<long long>());
        std::sort(times.begin(), times.end());
        for (std::size_t i = 1; i < times.size(); ++i)
            gaps.push_back(times[i] - times[i - 1]);
        if (gaps.empty()) return -1;
        std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
        return gaps[gaps.size() / 2];
    }

    void point(double heading) {
        std::ostringstream cmd;
        cmd << R"({"cmd":"point","heading":)" << heading << R"(,"id":"p)" << ++commands_ << R"("})";
        const auto ack = send_command(probe_, cmd.str());
        ASSERT_TRUE(ack) << cmd.str() << "\n" << logs();
        ASSERT_EQ(Json::parse(ack->payload).value("ok", false), true) << ack->payload;
    }

    // The motor commands the simulator logged, in order ("command 'kd118'" -> "kd118").
    std::vector<std::string> sim_commands() const {
        std::vector<std::string> v;
        std::istringstream in(read_file(sim_log()));
        for (std::string line; std::getline(in, line);) {
            const auto at = line.find("command '");
            if (at == std::string::npos) continue;
            const auto start = at + 9;
            v.push_back(line.substr(start, line.find('\'', start) - start));
        }
        return v;
    }

    // The daemon's and the simulator's logs, and the headings of the CamEvents so far.
    std::string logs() const {
        std::string headings;
        for (const auto& e : events(probe_))
            headings += " " + e.value("heading", Json()).dump();
        return tower_.log() + "\n--- sim ---\n" + read_file(sim_log()) +
               "\n--- CamEvent headings:" + headings;
    }

    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }

    Process sim_;
    int commands_ = 0;  // each Command needs its own id (a repeated one is not run again)
};

TEST_F(RestReuseE2E, BackToBackCyclesWhileStillSendNoNewKdAndAMoveGetsAFullStopAgain) {
    start_sim();
    start_daemon(true);
    ASSERT_TRUE(wait_events_at(1180, 8, 30s)) << logs();
    EXPECT_EQ(sim_commands(), std::vector<std::string>{"kd118"}) << logs();

    point(200);
    ASSERT_TRUE(wait_events_at(2000, 8, 30s)) << logs();
    point(118);
    ASSERT_TRUE(wait_events_at(1180, 8, 30s)) << logs();
    // Each move stopped the gimbal once; 8 cycles at each heading sent nothing more.
    const std::vector<std::string> want = {"kd118", "kd200", "kd118"};
    EXPECT_EQ(sim_commands(), want) << logs();
}

TEST_F(RestReuseE2E, WithReuseRestOffEveryCycleSendsItsKd) {
    start_sim();
    start_daemon(false);
    ASSERT_TRUE(wait_events_at(1180, 8, 30s)) << logs();
    // Every CamEvent is one cycle, and each cycle sent its kd before it triggered.
    const auto cmds = sim_commands();
    EXPECT_GE(std::count(cmds.begin(), cmds.end(), "kd118"), 8) << logs();
    EXPECT_EQ(std::count(cmds.begin(), cmds.end(), "kd118"), static_cast<long>(cmds.size()));
}

// The simulator sends a line every 50 ms; a 64 x 48 frame is saved in a few ms.
TEST_F(RestReuseE2E, AYoungStillLineStartsTheNextCycleAtOnceWhereTheLineRuleWaitsForALine) {
    start_sim();
    start_daemon(true);
    ASSERT_TRUE(wait_events_at(1180, 12, 30s)) << logs();
    const long long young = median_gap_at(1180);
    EXPECT_GE(young, 0);
    EXPECT_LT(young, 25) << "cycles still wait for the lines\n" << logs();
    tower_.stop();

    probe_.clear();
    start_daemon(true, 0);
    ASSERT_TRUE(wait_events_at(1180, 12, 30s)) << logs();
    EXPECT_GE(median_gap_at(1180), 40) << "cycles did not wait for their lines\n" << logs();
}

}  // namespace
}  // namespace fg::test
