// SerialLink against the real firegimbal-sim process over a pty: valid lines arrive,
// commands reach the simulator, killing the simulator closes the link, restarting it on
// the same --link reopens the link by itself, and a device missing at start is retried
// until it appears.

#include "io/serial_link.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <optional>
#include <thread>
#include <variant>

#include "core/telemetry_codec.hpp"
#include "tests/support/io_thread.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr auto kTimeout = 10s;

/// What the link reported; filled on the io thread, waited on by the test thread.
class Recorder {
  public:
    void line(std::string_view l) {
        std::lock_guard lk(m_);
        lines_.emplace_back(l);
        cv_.notify_all();
    }
    void state(bool open, const std::string& reason) {
        std::lock_guard lk(m_);
        states_.emplace_back(open, reason);
        cv_.notify_all();
    }
    void overlong() {
        std::lock_guard lk(m_);
        ++overlong_;
        cv_.notify_all();
    }
    /// Waits until at least n overlong lines were reported; false on timeout.
    bool wait_overlong(int n) {
        std::unique_lock lk(m_);
        return cv_.wait_for(lk, kTimeout, [&] { return overlong_ >= n; });
    }
    /// Waits until pred(lines, states) holds; false on timeout.
    template <class Pred>
    bool wait(Pred pred, std::chrono::milliseconds timeout = kTimeout) {
        std::unique_lock lk(m_);
        return cv_.wait_for(lk, timeout, [&] { return pred(lines_, states_); });
    }
    std::vector<std::string> lines() {
        std::lock_guard lk(m_);
        return lines_;
    }
    std::vector<std::pair<bool, std::string>> states() {
        std::lock_guard lk(m_);
        return states_;
    }

  private:
    std::mutex m_;
    std::condition_variable cv_;
    std::vector<std::string> lines_;
    std::vector<std::pair<bool, std::string>> states_;
    int overlong_ = 0;
};

using Lines = std::vector<std::string>;
using States = std::vector<std::pair<bool, std::string>>;

int opens(const States& s) {
    return static_cast<int>(std::count_if(s.begin(), s.end(), [](auto& x) { return x.first; }));
}
int closes(const States& s) {
    return static_cast<int>(std::count_if(s.begin(), s.end(), [](auto& x) { return !x.first; }));
}

bool parses(const std::string& line) {
    return std::holds_alternative<MotorTelemetry>(parse_telemetry(line));
}

/// The link on an io_context running on its own thread; every call goes through post.
class LinkFixture : public ::testing::Test {
  protected:
    void open_link(const std::string& device) {
        SerialSettings s;
        s.device = device;
        s.reopen_min = 20ms;
        s.reopen_max = 200ms;
        link_ = std::make_unique<SerialLink>(
            io_.io(), s,
            SerialLink::Handlers{[this](std::string_view l) { rec_.line(l); },
                                 [this](bool o, const std::string& r) { rec_.state(o, r); },
                                 [this] { rec_.overlong(); }});
        on_io([this] { link_->start(); });
    }
    /// Runs f on the io thread and waits for it.
    void on_io(std::function<void()> f) { io_.run(std::move(f), kTimeout); }
    test::Process start_sim(const fs::path& link, const std::string& log_name,
                            const std::string& control_fifo = {}) {
        std::vector<std::string> args = {test::bin_path("firegimbal-sim"),
                                         "--link",
                                         link.string(),
                                         "--telemetry-hz",
                                         "100",
                                         "--slew",
                                         "360",
                                         "--accel",
                                         "3600",
                                         "--settle-ms",
                                         "50"};
        if (!control_fifo.empty()) args.insert(args.end(), {"--control", control_fifo});
        auto p = test::Process::spawn(args, dir_.path() / log_name);
        if (!control_fifo.empty()) {
            EXPECT_TRUE(test::wait_until([&] { return fs::exists(control_fifo); }, kTimeout));
        }
        // The link exists once the pty is open: no event to wait on across processes.
        EXPECT_TRUE(test::wait_until([&] { return fs::is_symlink(link); }, kTimeout));
        return p;
    }
    /// Sends kd45; true once telemetry reports the gimbal at 45 degrees.
    bool drive_to_45() {
        on_io([this] { EXPECT_FALSE(link_->send("kd45")); });
        return rec_.wait([](const Lines& lines, const States&) {
            if (lines.empty()) return false;
            const auto t = parse_telemetry(lines.back());
            return std::holds_alternative<MotorTelemetry>(t) &&
                   std::get<MotorTelemetry>(t).hdg == 45.0;
        });
    }
    void TearDown() override {
        if (link_) on_io([this] { link_.reset(); });
        io_.stop();
    }

    test::TempDir dir_{"fg-serial"};
    test::IoThread io_;
    Recorder rec_;
    std::unique_ptr<SerialLink> link_;
};

TEST_F(LinkFixture, ReceivesValidTelemetryFromTheSimulator) {
    const fs::path dev = dir_.path() / "ttySIM";
    auto sim = start_sim(dev, "sim.log");
    open_link(dev.string());
    ASSERT_TRUE(rec_.wait([](const Lines& l, const States&) { return l.size() >= 20; }));
    for (const auto& line : rec_.lines())
        EXPECT_TRUE(parses(line)) << line;
    EXPECT_EQ(rec_.states().front(), std::make_pair(true, std::string()));
}

TEST_F(LinkFixture, CommandsReachTheSimulator) {
    const fs::path dev = dir_.path() / "ttySIM";
    auto sim = start_sim(dev, "sim.log");
    open_link(dev.string());
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return opens(s) == 1; }));
    ASSERT_TRUE(drive_to_45());
    EXPECT_NE(test::read_file(dir_.path() / "sim.log").find("command 'kd45'"), std::string::npos);
}

TEST_F(LinkFixture, ReopensByItselfWhenTheSimulatorComesBack) {
    const fs::path dev = dir_.path() / "ttySIM";
    auto sim = start_sim(dev, "sim1.log");
    open_link(dev.string());
    ASSERT_TRUE(rec_.wait([](const Lines& l, const States&) { return l.size() >= 5; }));

    sim.signal(SIGKILL);  // an unplug: no goodbye, the symlink is left dangling
    // Dangling at a path no pty can take: the freed /dev/pts number may go to another
    // process's new pty at once (a busy machine), and the link would open that one.
    fs::remove(dev);
    fs::create_symlink(dir_.path() / "unplugged", dev);
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return closes(s) >= 1; }));
    const auto lost = rec_.states().at(1);
    EXPECT_FALSE(lost.first);
    EXPECT_NE(lost.second.find(dev.string()), std::string::npos) << lost.second;
    const std::size_t before = rec_.lines().size();

    auto sim2 = start_sim(dev, "sim2.log");
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return opens(s) == 2; }));
    ASSERT_TRUE(rec_.wait([&](const Lines& l, const States&) { return l.size() >= before + 5; }));
    const auto lines = rec_.lines();
    for (std::size_t i = before; i < lines.size(); ++i)
        EXPECT_TRUE(parses(lines[i])) << lines[i];
    EXPECT_EQ(link_->reopen_count(), 1u);
}

TEST_F(LinkFixture, CleanSimulatorExitClosesTheLinkAndRemovesTheSymlink) {
    const fs::path dev = dir_.path() / "ttySIM";
    auto sim = start_sim(dev, "sim.log");
    open_link(dev.string());
    ASSERT_TRUE(rec_.wait([](const Lines& l, const States&) { return !l.empty(); }));
    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait_exit(kTimeout), 0);
    EXPECT_FALSE(fs::exists(fs::symlink_status(dev)));
    EXPECT_TRUE(rec_.wait([](const Lines&, const States& s) { return closes(s) >= 1; }));
    EXPECT_FALSE(link_->is_open());
}

TEST_F(LinkFixture, RetriesADeviceMissingAtStartUntilItAppears) {
    const fs::path dev = dir_.path() / "ttyLATE";
    open_link(dev.string());
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return closes(s) == 1; }));
    const auto missing = rec_.states().front();
    EXPECT_FALSE(missing.first);
    EXPECT_NE(missing.second.find(dev.string()), std::string::npos) << missing.second;
    EXPECT_NE(missing.second.find("No such file"), std::string::npos) << missing.second;

    auto sim = start_sim(dev, "sim.log");
    ASSERT_TRUE(
        rec_.wait([](const Lines& l, const States& s) { return opens(s) == 1 && l.size() >= 3; }));
    for (const auto& line : rec_.lines())
        EXPECT_TRUE(parses(line)) << line;
    // Repeated failures with the same reason were reported once, not once per retry.
    EXPECT_EQ(closes(rec_.states()), 1);
}

// Issue 9 item 5: a command sent while the port is closed used to vanish silently.
TEST_F(LinkFixture, SendOnAClosedPortIsAnErrorTheCallerSeesAndIsCounted) {
    const fs::path dev = dir_.path() / "ttyGONE";
    open_link(dev.string());
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return closes(s) == 1; }));
    std::optional<std::string> error;
    on_io([&] { error = link_->send("kd45"); });
    ASSERT_TRUE(error.has_value());
    EXPECT_NE(error->find(dev.string()), std::string::npos) << *error;
    EXPECT_NE(error->find("No such file"), std::string::npos) << *error;  // why it is closed
    EXPECT_NE(error->find("'kd45' not sent"), std::string::npos) << *error;
    on_io([&] { error = link_->send("p"); });
    EXPECT_TRUE(error.has_value());
    EXPECT_EQ(link_->commands_dropped(), 2u);

    auto sim = start_sim(dev, "sim.log");  // once open, sends go through again
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return opens(s) == 1; }));
    on_io([&] { error = link_->send("kd45"); });
    EXPECT_FALSE(error.has_value()) << *error;
    EXPECT_EQ(link_->commands_dropped(), 2u);
}

// Issue 9 item 11: wrong-baud garbage (lines over 512 bytes) was discarded unseen.
TEST_F(LinkFixture, OverlongLinesAreReportedAndCountedAndGoodLinesFollow) {
    const fs::path dev = dir_.path() / "ttySIM";
    const fs::path fifo = dir_.path() / "sim-control";
    auto sim = start_sim(dev, "sim.log", fifo.string());
    open_link(dev.string());
    ASSERT_TRUE(rec_.wait([](const Lines& l, const States&) { return l.size() >= 3; }));
    EXPECT_EQ(link_->overlong_lines(), 0u);
    std::ofstream(fifo) << "garble on\n";
    ASSERT_TRUE(rec_.wait_overlong(5));
    EXPECT_GE(link_->overlong_lines(), 5u);
    std::ofstream(fifo) << "garble off\n";
    const std::size_t before = rec_.lines().size();
    ASSERT_TRUE(rec_.wait([&](const Lines& l, const States&) { return l.size() >= before + 3; }));
    const auto lines = rec_.lines();
    for (std::size_t i = before; i < lines.size(); ++i) {
        EXPECT_LE(lines[i].size(), 512u);
        EXPECT_TRUE(parses(lines[i])) << lines[i];
    }
    EXPECT_TRUE(link_->is_open());  // noise is counted, not a reason to close
}

// /dev/serial/by-id style: the configured path is a stable link to whatever node the
// adapter got. After an unplug the adapter comes back as another node and the by-id
// link is re-pointed (udev does that); the link reopens the same configured path.
TEST_F(LinkFixture, ByIdPathReopensAfterReEnumerationToAnotherNode) {
    const fs::path by_id_dir = dir_.path() / "serial" / "by-id";
    fs::create_directories(by_id_dir);
    const fs::path by_id = by_id_dir / "usb-firegimbal_Motor_Controller_0001-if00";
    auto sim = start_sim(dir_.path() / "ttyACM0", "sim1.log");
    fs::create_symlink("../../ttyACM0", by_id);  // relative, as udev makes them
    open_link(by_id.string());
    ASSERT_TRUE(rec_.wait([](const Lines& l, const States&) { return l.size() >= 5; }));

    sim.signal(SIGKILL);
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return closes(s) >= 1; }));
    EXPECT_NE(rec_.states().at(1).second.find(by_id.string()), std::string::npos)
        << rec_.states().at(1).second;
    fs::remove(by_id);
    auto sim2 = start_sim(dir_.path() / "ttyACM1", "sim2.log");  // a new node
    fs::create_symlink("../../ttyACM1", by_id);
    ASSERT_TRUE(rec_.wait([](const Lines&, const States& s) { return opens(s) == 2; }));
    ASSERT_TRUE(drive_to_45());
    EXPECT_NE(test::read_file(dir_.path() / "sim2.log").find("command 'kd45'"), std::string::npos);
}

}  // namespace
}  // namespace fg
