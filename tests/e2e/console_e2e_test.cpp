// Black-box: the operator console of the real `firegimbal --sim` (with a real
// mosquitto). A session on a pty, as an operator at a terminal types it; stdin as a
// pipe that ends; and the daemon with stdin on /dev/null and with stdin closed, as
// under systemd, where it must run on without a console.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <termios.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include "io/unique_fd.hpp"
#include "tests/support/output_reader.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// A pseudo-terminal: the test holds the master, the daemon gets the slave as its
// stdin and stdout. Canonical mode (lines, as at a terminal), echo off so the
// master shows only the daemon's answers.
struct Pty {
    UniqueFd master;
    UniqueFd slave;

    Pty() {
        master.reset(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
        if (master.get() < 0 || ::grantpt(master.get()) != 0 || ::unlockpt(master.get()) != 0) {
            throw std::runtime_error("posix_openpt failed");
        }
        slave.reset(::open(::ptsname(master.get()), O_RDWR | O_NOCTTY | O_CLOEXEC));
        if (slave.get() < 0) throw std::runtime_error("cannot open the pty's slave");
        termios t{};
        ::tcgetattr(slave.get(), &t);
        t.c_lflag &= ~static_cast<tcflag_t>(ECHO | ECHONL);
        ::tcsetattr(slave.get(), TCSANOW, &t);
    }
};

void type(int fd, const std::string& line) {
    ASSERT_TRUE(type_line(fd, line)) << line;
}

class ConsoleE2E : public TowerTest {
  protected:
    ConsoleE2E() : TowerTest(Options{.dir_prefix = "fg-console"}) {}

    void SetUp() override {
        TowerTest::SetUp();
        tower_.config()
            .remove("mqtt", "reconnect_max_s")
            .set("sim", "settle_ms", 50LL)
            .cameras({"RGB"}, 64, 48);
    }

    std::string log_text() const { return tower_.log(); }

    Process& start(const Process::Stdio& stdio) {
        return tower_.start(TowerUnderTest::Launch().on(stdio));
    }

    bool log_says(const std::string& text, std::chrono::milliseconds timeout) {
        return tower_.log_shows(text, 1, timeout);
    }

    // The daemon works without a console: a CamEvent arrives, then SIGTERM exits 0.
    void expect_runs_and_stops(Process& daemon) {
        ASSERT_TRUE(probe_.wait_for(MqttProbe::on_topic(topic("CamEvent")), 30s)) << log_text();
        EXPECT_TRUE(daemon.running());
        tower_.stop();
    }
};

TEST_F(ConsoleE2E, SessionOnATerminal) {
    Pty pty;
    auto& daemon = start({pty.slave.get(), pty.slave.get()});
    pty.slave.reset();  // the daemon holds it now; EIO on the master once it exits
    OutputReader out(pty.master.get());

    type(pty.master.get(), "help");
    ASSERT_TRUE(out.wait_for("quit ", 15s)) << out.seen() << log_text();
    EXPECT_NE(out.seen().find("point HDG"), std::string::npos) << out.seen();

    type(pty.master.get(), "point 200");
    ASSERT_TRUE(out.wait_for("ok: point", 10s)) << out.seen() << log_text();
    type(pty.master.get(), "  STATUS ");
    ASSERT_TRUE(out.wait_for("mode point, target 200.00 deg", 10s)) << out.seen();
    ASSERT_TRUE(out.wait_for("last error:", 5s)) << out.seen();
    // It took effect through Daemon::execute: the published Status says so too.
    EXPECT_TRUE(wait_status(
        probe_,
        [](const Json& j) { return j.at("mode") == "point" && j.at("target_heading") == 200.0; },
        15s))
        << log_text();

    type(pty.master.get(), "jump 20");
    ASSERT_TRUE(out.wait_for("error: unknown command 'jump': allowed: status, point HDG", 10s))
        << out.seen();
    type(pty.master.get(), "point");
    ASSERT_TRUE(out.wait_for("error: 'point' needs a heading", 10s)) << out.seen();
    // Parsed, then refused by Daemon::execute (the controller takes printable ASCII only).
    type(pty.master.get(), "raw a\x01b");
    ASSERT_TRUE(out.wait_for("error: raw: ", 10s)) << out.seen() << log_text();

    type(pty.master.get(), "sweep");
    ASSERT_TRUE(out.wait_for("ok: sweep", 10s)) << out.seen();
    type(pty.master.get(), "status");
    ASSERT_TRUE(out.wait_for("mode sweep\n", 10s)) << out.seen();

    type(pty.master.get(), "raw p");
    ASSERT_TRUE(out.wait_for("ok: raw", 10s)) << out.seen();
    EXPECT_TRUE(log_says("raw command to the motor controller: 'p'", 5s)) << log_text();

    type(pty.master.get(), "quit");
    EXPECT_EQ(daemon.wait_exit(20s), 0) << log_text();
    // Shut down as on SIGTERM: the retained Availability says offline.
    EXPECT_TRUE(probe_.wait_for(MqttProbe::message_is(topic("Availability"), "offline"), 5s));
}

TEST_F(ConsoleE2E, PipedCommandsThenEndOfInputKeepsTheDaemonRunning) {
    int in[2];
    int out[2];
    ASSERT_EQ(::pipe2(in, O_CLOEXEC), 0);
    ASSERT_EQ(::pipe2(out, O_CLOEXEC), 0);
    UniqueFd in_read(in[0]), in_write(in[1]), out_read(out[0]), out_write(out[1]);
    auto& daemon = start({in_read.get(), out_write.get()});
    in_read.reset();
    out_write.reset();
    OutputReader answers(out_read.get());

    type(in_write.get(), "pause");
    type(in_write.get(), "status");
    ASSERT_TRUE(answers.wait_for("ok: pause", 15s)) << answers.seen() << log_text();
    ASSERT_TRUE(answers.wait_for("mode pause", 10s)) << answers.seen();
    type(in_write.get(), "sweep");
    ASSERT_TRUE(answers.wait_for("ok: sweep", 10s)) << answers.seen();
    in_write.reset();  // end of input
    ASSERT_TRUE(log_says("console off: end of input on stdin", 10s)) << log_text();
    expect_runs_and_stops(daemon);
}

TEST_F(ConsoleE2E, StdinOnDevNullRunsWithoutAConsole) {
    UniqueFd null_in(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    auto& daemon = start({null_in.get(), Process::Stdio::kClosed});
    ASSERT_TRUE(log_says("console off: stdin is a device that is not a terminal", 15s))
        << log_text();
    expect_runs_and_stops(daemon);
}

TEST_F(ConsoleE2E, StdinClosedRunsWithoutAConsole) {
    auto& daemon = start({Process::Stdio::kClosed, Process::Stdio::kClosed});
    ASSERT_TRUE(log_says("console off: stdin is closed", 15s)) << log_text();
    expect_runs_and_stops(daemon);
}

}  // namespace
}  // namespace fg::test
