// SimController in-process over a real pty, read by the real SerialLink: telemetry that
// parses, kd90 driving the heading to 90.00 with is_moving reporting stationary in both
// polarities, bytes nobody reads dropped without stalling the loop, and the symlink.
// Then the firegimbal-sim program's command line: first stdout line, exit codes.

#include "sim/sim_controller.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <condition_variable>
#include <filesystem>
#include <future>
#include <mutex>
#include <thread>
#include <variant>

#include "app/homing.hpp"
#include "core/telemetry_codec.hpp"
#include "io/serial_link.hpp"
#include "tests/support/io_thread.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr auto kTimeout = 10s;

Config::Sim fast_physics() {
    Config::Sim s;
    s.slew_deg_s = 360.0;
    s.accel_deg_s2 = 3600.0;
    s.settle_ms = 50;
    s.telemetry_hz = 100.0;
    return s;
}

/// Telemetry and commands seen; filled on the io thread, waited on by the test thread.
class Recorder {
  public:
    void add(std::vector<std::string>& to, std::string_view s) {
        std::lock_guard lk(m_);
        to.emplace_back(s);
        cv_.notify_all();
    }
    template <class Pred>
    bool wait(Pred pred, std::chrono::milliseconds timeout = kTimeout) {
        std::unique_lock lk(m_);
        return cv_.wait_for(lk, timeout, pred);
    }
    std::vector<std::string> snapshot(const std::vector<std::string>& v) {
        std::lock_guard lk(m_);
        return v;
    }
    std::vector<std::string> lines, commands;

  private:
    std::mutex m_;
    std::condition_variable cv_;
};

std::optional<MotorTelemetry> parsed(const std::string& line) {
    const auto r = parse_telemetry(line);
    if (const auto* t = std::get_if<MotorTelemetry>(&r)) return *t;
    return std::nullopt;
}

class SimFixture : public ::testing::Test {
  protected:
    void make_sim(int stationary, std::string link = {}, double hz = 100.0) {
        Config::Sim physics = fast_physics();
        physics.telemetry_hz = hz;
        sim_ = std::make_unique<SimController>(io_.io(), physics, stationary, std::move(link));
        sim_->set_on_command([this](const std::string& c) { rec_.add(rec_.commands, c); });
        on_io([this] { sim_->start(); });
    }
    void attach_link() {
        SerialSettings s;
        s.device = sim_->device_path();
        s.reopen_min = 20ms;
        link_ = std::make_unique<SerialLink>(
            io_.io(), s,
            SerialLink::Handlers{[this](std::string_view l) { rec_.add(rec_.lines, l); },
                                 [](bool, const std::string&) {},
                                 {}});
        on_io([this] { link_->start(); });
    }
    void on_io(std::function<void()> f) { io_.run(std::move(f), kTimeout); }
    void TearDown() override {
        on_io([this] {
            link_.reset();
            sim_.reset();
        });
        io_.stop();
    }

    test::IoThread io_;
    Recorder rec_;
    std::unique_ptr<SimController> sim_;
    std::unique_ptr<SerialLink> link_;
};

TEST_F(SimFixture, StreamsTelemetryThatParses) {
    make_sim(1);
    attach_link();
    ASSERT_TRUE(rec_.wait([&] { return rec_.lines.size() >= 10; }));
    for (const auto& line : rec_.snapshot(rec_.lines)) {
        const auto t = parsed(line);
        ASSERT_TRUE(t) << line;
        EXPECT_EQ(t->hdg, 0.0);
        EXPECT_EQ(t->is_moving, 1);
    }
}

class SimPolarity : public SimFixture, public ::testing::WithParamInterface<int> {};

TEST_P(SimPolarity, Kd90ReachesNinetyAndReportsStationary) {
    const int stationary = GetParam();
    make_sim(stationary);
    attach_link();
    ASSERT_TRUE(rec_.wait([&] { return !rec_.lines.empty(); }));
    on_io([this] { EXPECT_FALSE(link_->send("kd90")); });
    bool saw_stepping = false;
    const bool arrived = rec_.wait([&] {
        for (const auto& line : rec_.lines) {
            const auto t = parsed(line);
            if (!t) continue;
            if (t->is_moving != stationary) saw_stepping = true;
            if (saw_stepping && t->hdg == 90.0 && t->is_moving == stationary) return true;
        }
        return false;
    });
    EXPECT_TRUE(saw_stepping) << "is_moving never reported stepping";
    ASSERT_TRUE(arrived) << "hdg never reached 90.00 while stationary";
    ASSERT_TRUE(rec_.wait([&] { return !rec_.commands.empty(); }));
    EXPECT_EQ(rec_.snapshot(rec_.commands).front(), "kd90");
    EXPECT_NEAR(sim_->heading(), 90.0, MotorModel::kSettleAmplitudeDeg);
}

INSTANTIATE_TEST_SUITE_P(BothPolarities, SimPolarity, ::testing::Values(0, 1));

TEST_F(SimFixture, UnknownCommandsAreCounted) {
    make_sim(1);
    attach_link();
    on_io([this] {
        EXPECT_FALSE(link_->send("zz"));
        EXPECT_FALSE(link_->send("p"));
    });
    ASSERT_TRUE(rec_.wait([&] { return rec_.commands.size() == 2; }));
    EXPECT_EQ(rec_.snapshot(rec_.commands), (std::vector<std::string>{"zz", "p"}));
    EXPECT_EQ(sim_->unknown_commands(), 1u);
}

TEST_F(SimFixture, UnreadTelemetryIsDroppedAndAClientGetsFreshLines) {
    make_sim(1, {}, 1000.0);
    // Nobody reads the slave: its queue fills, then lines are dropped, not blocked on.
    ASSERT_TRUE(test::wait_until([&] { return sim_->bytes_dropped() > 0; }, 20s));
    on_io([] {});  // the loop is still responsive
    attach_link();
    ASSERT_TRUE(rec_.wait([&] { return rec_.lines.size() >= 3; }));
    for (const auto& line : rec_.snapshot(rec_.lines))
        EXPECT_TRUE(parsed(line)) << line;
}

TEST_F(SimFixture, KeepsASymlinkAndRemovesItOnDestruction) {
    test::TempDir dir("fg-sim");
    const fs::path link = dir.path() / "ttySIM";
    test::write_file(link, "stale");  // replaced, not an error
    make_sim(1, link.string());
    EXPECT_EQ(sim_->device_path(), link.string());
    ASSERT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(fs::read_symlink(link).string().rfind("/dev/pts/", 0), 0u);
    attach_link();
    ASSERT_TRUE(rec_.wait([&] { return !rec_.lines.empty(); }));
    on_io([this] {
        link_.reset();
        sim_.reset();
    });
    EXPECT_FALSE(fs::exists(fs::symlink_status(link)));
}

// --- the firegimbal-sim program --------------------------------------------------------

TEST(FiregimbalSim, PrintsTheDevicePathFirstAndExitsZeroOnSigint) {
    test::TempDir dir("fg-sim");
    const fs::path link = dir.path() / "ttySIM";
    const fs::path log = dir.path() / "sim.log";
    auto sim =
        test::Process::spawn({test::bin_path("firegimbal-sim"), "--link", link.string()}, log);
    ASSERT_TRUE(test::wait_until(
        [&] { return test::read_file(log).find('\n') != std::string::npos; }, kTimeout));
    const std::string out = test::read_file(log);
    EXPECT_EQ(out.substr(0, out.find('\n')), link.string());
    sim.signal(SIGINT);
    // Its log says whether the signal was seen ("signal 2: stopping") and where it stopped:
    // a TSan run in CI once saw no exit within the timeout.
    EXPECT_EQ(sim.wait_exit(kTimeout), 0) << test::read_file(log);
    EXPECT_FALSE(fs::exists(fs::symlink_status(link)));
}

TEST(FiregimbalSim, BadFlagsExit64NamingTheFlag) {
    test::TempDir dir("fg-sim");
    const struct {
        std::vector<std::string> args;
        std::string says;
    } cases[] = {
        {{"--slew", "0"}, "--slew = 0: out of range, allowed (0, 720]"},
        {{"--stationary-is-moving", "2"}, "--stationary-is-moving = 2: allowed 0 or 1"},
        {{"--start-heading", "360"}, "--start-heading = 360: out of range, allowed [0, 360)"},
        {{"--telemetry-hz", "fast"}, "--telemetry-hz"},
        {{"--no-such-flag"}, "no-such-flag"},
    };
    int i = 0;
    for (const auto& c : cases) {
        const fs::path log = dir.path() / ("bad" + std::to_string(i++) + ".log");
        std::vector<std::string> argv{test::bin_path("firegimbal-sim")};
        argv.insert(argv.end(), c.args.begin(), c.args.end());
        auto p = test::Process::spawn(argv, log);
        EXPECT_EQ(p.wait_exit(kTimeout), 64) << c.says;
        EXPECT_NE(test::read_file(log).find(c.says), std::string::npos) << test::read_file(log);
    }
}

TEST(FiregimbalSim, HelpListsTheFlagsAndExitsZero) {
    test::TempDir dir("fg-sim");
    const fs::path log = dir.path() / "help.log";
    auto p = test::Process::spawn({test::bin_path("firegimbal-sim"), "--help"}, log);
    EXPECT_EQ(p.wait_exit(kTimeout), 0);
    const std::string help = test::read_file(log);
    for (const char* flag : {"--link", "--telemetry-hz", "--slew", "--accel", "--settle-ms",
                             "--step", "--stationary-is-moving", "--start-heading", "--version"})
        EXPECT_NE(help.find(flag), std::string::npos) << flag;
}

// The daemon's Homing over the real serial link: the simulator receives r, e, q, then
// nothing for the configured wait, then y, ud56, in that order.
TEST_F(SimFixture, HomingSequenceArrivesInOrderWithTheWait) {
    make_sim(1);
    attach_link();
    ASSERT_TRUE(rec_.wait([&] { return !rec_.lines.empty(); }));  // the link is open
    std::mutex m;
    std::vector<std::pair<std::string, Clock::time_point>> seen;
    on_io([&] {
        sim_->set_on_command([&](const std::string& c) {
            std::lock_guard lk(m);
            seen.emplace_back(c, Clock::now());
            rec_.add(rec_.commands, c);
        });
    });
    std::unique_ptr<Homing> homing;
    std::vector<Clock::time_point> sent_at;
    std::promise<void> done;
    on_io([&] {
        homing = std::make_unique<Homing>(io_.io(), 400ms, [&, this](const std::string& l) {
            sent_at.push_back(Clock::now());  // io thread; read after done
            return link_->send(l);
        });
        EXPECT_FALSE(homing->start([&](const std::string& error) {
            EXPECT_EQ(error, "");
            done.set_value();
        }));
        EXPECT_TRUE(homing->active());
        EXPECT_EQ(homing->progress().step, "q");  // r, e, q sent; now waiting
        EXPECT_TRUE(homing->progress().wait_until.has_value());
    });
    ASSERT_EQ(done.get_future().wait_for(kTimeout), std::future_status::ready);
    ASSERT_TRUE(rec_.wait([&] { return rec_.commands.size() >= 5; }));
    std::lock_guard lk(m);
    std::vector<std::string> lines;
    for (const auto& [line, t] : seen)
        lines.push_back(line);
    EXPECT_EQ(lines, (std::vector<std::string>{"r", "e", "q", "y", "ud56"}));
    ASSERT_EQ(sent_at.size(), 5u);
    EXPECT_GE(sent_at[3] - sent_at[2], 400ms);  // the daemon waited the full time
    // What the simulator saw: the same gap, give or take the pty's delivery latency.
    const auto gap = seen[3].second - seen[2].second;
    EXPECT_GE(gap, 350ms);
    EXPECT_LT(gap, 2s);
    EXPECT_LT(seen[2].second - seen[0].second, 300ms);  // no wait before q
    on_io([&] {
        EXPECT_FALSE(homing->active());
        EXPECT_EQ(homing->progress().result, "done");
        homing.reset();
    });
}

// Fault injection: a stall freezes the axis and raises sgt_stat, deviation raises
// deviation_warn, silence stops the lines; an unknown control line changes nothing.
TEST_F(SimFixture, InjectedFaultsShowInTheTelemetry) {
    make_sim(1);
    attach_link();
    ASSERT_TRUE(rec_.wait([&] { return !rec_.lines.empty(); }));
    auto last = [&] { return parsed(rec_.snapshot(rec_.lines).back()); };
    on_io([&] {
        EXPECT_FALSE(sim_->control("stall on"));
        EXPECT_FALSE(link_->send("kd90"));
    });
    const auto n = rec_.snapshot(rec_.lines).size();
    ASSERT_TRUE(rec_.wait([&] { return rec_.lines.size() >= n + 20; }));
    auto t = last();
    ASSERT_TRUE(t);
    EXPECT_EQ(t->sgt_stat, 1);
    EXPECT_EQ(t->hdg, 0.0);      // stalled: never moved
    EXPECT_EQ(t->is_moving, 0);  // and says it is still trying
    on_io([&] {
        EXPECT_FALSE(sim_->control("stall off"));
        EXPECT_FALSE(sim_->control("deviation on"));
        const auto err = sim_->control("wobble on");
        ASSERT_TRUE(err);
        EXPECT_NE(err->find("wobble on"), std::string::npos);
        EXPECT_NE(err->find("allowed"), std::string::npos);
    });
    ASSERT_TRUE(rec_.wait([&] {
        const auto x = parsed(rec_.lines.back());
        return x && x->hdg == 90.0 && x->deviation_warn == 1 && x->sgt_stat == 0;
    }));
    on_io([&] { EXPECT_FALSE(sim_->control("silence on")); });
    const auto sent = sim_->telemetry_sent();
    std::this_thread::sleep_for(200ms);  // proving an absence: nothing to wait on
    EXPECT_LE(sim_->telemetry_sent(), sent + 1);
    on_io([&] { EXPECT_FALSE(sim_->control("clear")); });
    ASSERT_TRUE(rec_.wait([&] {
        const auto x = parsed(rec_.lines.back());
        return x && x->deviation_warn == 0 && rec_.lines.size() > n + 40;
    }));
}

// `flood on` (the soak's telemetry_flood): the controller streams 1000 lines a second
// instead of its configured rate, each still a whole telemetry line; `flood off` goes back.
// At the 10 lines/s configured here, 300 lines within the wait would take 30 s.
TEST_F(SimFixture, AFloodStreamsAThousandWholeLinesASecondUntilItIsSwitchedOff) {
    make_sim(1, {}, 10.0);
    attach_link();
    ASSERT_TRUE(rec_.wait([&] { return !rec_.lines.empty(); }));
    on_io([&] { EXPECT_FALSE(sim_->control("flood on")); });
    const auto before = rec_.snapshot(rec_.lines).size();
    ASSERT_TRUE(rec_.wait([&] { return rec_.lines.size() >= before + 300; }, 5s))
        << "no flood: " << rec_.snapshot(rec_.lines).size() - before << " lines";
    for (const auto& line : rec_.snapshot(rec_.lines))
        EXPECT_TRUE(parsed(line)) << line;
    on_io([&] {
        EXPECT_FALSE(sim_->control("flood off"));
        EXPECT_FALSE(sim_->flooding());
    });
}

}  // namespace
}  // namespace fg
