// Black-box: the real `firegimbal --sim` as systemd runs it. The test is the
// service manager: it binds the NOTIFY_SOCKET the daemon reports to
// (tests/support/notify_socket), sets WATCHDOG_USEC, and for the journal
// tests makes the daemon's stderr the "journal stream" JOURNAL_STREAM names.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <csignal>
#include <regex>

#include "tests/support/notify_socket.hpp"
#include "tests/support/scoped_env.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

std::size_t count_matching(const std::vector<std::string>& datagrams,
                           const NotifySocket::Pred& pred) {
    std::size_t n = 0;
    for (const auto& d : datagrams)
        n += pred(d) ? 1 : 0;
    return n;
}

class SystemdE2E : public TowerTest {
  protected:
    // Only the daemon gets the variables: mosquitto (started in SetUp) would
    // send its own READY=1 to the socket otherwise.
    void start_under_systemd(std::optional<std::string> hang_s = std::nullopt) {
        socket_env_.set(notify_.path().string());
        watchdog_env_.set("400000");  // a ping every 200 ms
        watchdog_pid_env_.set(std::nullopt);
        hang_env_.set(hang_s);
        tower_.start();
        socket_env_.set(std::nullopt);
    }
    NotifySocket notify_{dir_.path()};
    ScopedEnv socket_env_{"NOTIFY_SOCKET"};
    ScopedEnv watchdog_env_{"WATCHDOG_USEC"};
    ScopedEnv watchdog_pid_env_{"WATCHDOG_PID"};
    ScopedEnv hang_env_{"FIREGIMBAL_TEST_HANG_LOOP_S"};
};

TEST_F(SystemdE2E, SaysReadyWithItsStatusThenPingsTheWatchdogAndStopsCleanly) {
    start_under_systemd();
    const auto ready = notify_.wait_for(has_line("READY=1"), 20s);
    ASSERT_TRUE(ready) << tower_.log();
    // READY=1 comes once the serial link and both cameras answered, with the first STATUS=.
    EXPECT_NE(ready->find("\nSTATUS=sweep, heading"), std::string::npos) << *ready;
    EXPECT_NE(ready->find("serial open, cameras 2/2"), std::string::npos) << *ready;

    for (int i = 0; i < 3; ++i)
        ASSERT_TRUE(notify_.wait_for(has_line("WATCHDOG=1"), 2s)) << "ping " << i;
    // The status line follows the capture: frames saved are counted in it.
    const std::regex saved("STATUS=sweep, heading [0-9.]+, [1-9][0-9]* saved");
    const auto status =
        notify_.wait_for([&](const std::string& d) { return std::regex_search(d, saved); }, 30s);
    ASSERT_TRUE(status) << tower_.log();

    tower_.stop();
    EXPECT_TRUE(notify_.wait_for(has_line("STOPPING=1"), 1s)) << "no STOPPING=1 before the exit";
    EXPECT_EQ(count_matching(notify_.received(), has_line("READY=1")), 1u);
}

TEST_F(SystemdE2E, ABlockedControlLoopStopsTheWatchdogPingsWhileItsBrokerLinkStaysUp) {
    start_under_systemd("8");  // longer than the 3 s window below, with room for a slow test
    ASSERT_TRUE(tower_.log_shows("test hook armed")) << tower_.log();
    ASSERT_TRUE(notify_.wait_for(has_line("READY=1"), 20s)) << tower_.log();
    ASSERT_TRUE(notify_.wait_for(has_line("WATCHDOG=1"), 2s));
    ASSERT_TRUE(wait_online(probe_, 15s));
    probe_.clear();

    tower_.process().signal(SIGUSR2);
    ASSERT_TRUE(tower_.log_shows("test hook: blocking the control loop")) << tower_.log();
    notify_.drain();  // pings sent before the loop blocked
    // Systemd would kill the daemon here (no ping for 400 ms); the test only watches.
    const auto during = notify_.wait_for(has_line("WATCHDOG=1"), 3s);
    EXPECT_FALSE(during) << "a ping from a blocked loop: " << *during;
    EXPECT_TRUE(tower_.process().running());
    // Paho's threads keep the broker link alive meanwhile: MQTT alone would not tell.
    EXPECT_FALSE(probe_.wait_for(MqttProbe::message_is(topic("Availability"), "offline"), 0ms));

    ASSERT_TRUE(tower_.log_shows("test hook: control loop released", 1, 15s));
    EXPECT_TRUE(notify_.wait_for(has_line("WATCHDOG=1"), 2s)) << "pings resume with the loop";
    tower_.stop();
}

TEST_F(SystemdE2E, WithoutTheTestVariableSigusr2IsNotAHangHook) {
    start_under_systemd();
    ASSERT_TRUE(notify_.wait_for(has_line("READY=1"), 20s)) << tower_.log();
    EXPECT_EQ(count_of(tower_.log(), "test hook"), 0u) << tower_.log();
    tower_.process().signal(SIGUSR2);  // the default action: the process ends
    EXPECT_EQ(tower_.process().wait_exit(10s), 128 + SIGUSR2);
}

// The journal stream: systemd connects stdout/stderr to journald and names the
// socket's device:inode in JOURNAL_STREAM. Here the daemon's stderr is its log
// file, so naming that file's device:inode makes the file the "journal".
class JournalE2E : public TowerTest {
  protected:
    std::string stream_of_log_file(long inode_offset = 0) {
        write_file(tower_.log_path(), "");
        struct stat st {};
        EXPECT_EQ(::stat(tower_.log_path().c_str(), &st), 0);
        return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino + inode_offset);
    }
    ScopedEnv notify_env_{"NOTIFY_SOCKET", std::nullopt};
    ScopedEnv journal_env_{"JOURNAL_STREAM"};
};

TEST_F(JournalE2E, LinesToTheJournalStreamCarrySyslogPrioritiesAndNoTimestamp) {
    journal_env_.set(stream_of_log_file());
    tower_.start();
    ASSERT_TRUE(tower_.log_shows("mqtt: connected")) << tower_.log();
    const std::string log = tower_.log();
    EXPECT_EQ(log.rfind("<6>firegimbal ", 0), 0u) << log;  // info: "firegimbal 0.1.0 starting"
    EXPECT_NE(log.find("\n<6>mqtt: connected\n"), std::string::npos) << log;
    EXPECT_FALSE(
        std::regex_search(log, std::regex("^\\d{4}-\\d\\d-\\d\\dT", std::regex::multiline)))
        << log;
    tower_.stop();
}

TEST_F(JournalE2E, AConfigurationErrorReachesTheJournalAsAnError) {
    journal_env_.set(stream_of_log_file());
    tower_.start(TowerUnderTest::Launch().with({"--set", "capture.interval_s=-1"}));
    EXPECT_EQ(tower_.process().wait_exit(10s), 78);
    EXPECT_EQ(tower_.log().rfind("<3>firegimbal: configuration error: ", 0), 0u) << tower_.log();
}

TEST_F(JournalE2E, AnInheritedJournalStreamNamingAnotherStreamLeavesTheTerminalFormat) {
    journal_env_.set(stream_of_log_file(1));
    tower_.start();
    ASSERT_TRUE(tower_.log_shows("mqtt: connected")) << tower_.log();
    const std::string log = tower_.log();
    EXPECT_EQ(log.find("<6>"), std::string::npos) << log;
    EXPECT_TRUE(
        std::regex_search(log, std::regex("\\d{4}-\\d\\d-\\d\\dT[0-9:.]+ info firegimbal ")))
        << log;
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
