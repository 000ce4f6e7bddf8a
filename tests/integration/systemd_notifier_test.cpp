// io/systemd_notifier against a real AF_UNIX datagram socket standing in for
// systemd's (tests/support/notify_socket): what libsystemd's sd_notify sends,
// and what the watchdog variables mean.
#include "io/systemd_notifier.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/notify_socket.hpp"
#include "tests/support/process.hpp"
#include "tests/support/scoped_env.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;

class SystemdNotifierTest : public ::testing::Test {
  protected:
    test::TempDir dir_{"fg-notify"};
    test::NotifySocket socket_{dir_.path()};
    test::ScopedEnv notify_{"NOTIFY_SOCKET", socket_.path().string()};
    test::ScopedEnv usec_{"WATCHDOG_USEC", std::nullopt};
    test::ScopedEnv pid_{"WATCHDOG_PID", std::nullopt};
};

TEST_F(SystemdNotifierTest, SendsEachNotificationAsOneDatagramToTheNotifySocket) {
    const auto n = SystemdNotifier::from_environment();
    ASSERT_TRUE(n.active());
    EXPECT_FALSE(n.notify("READY=1\nSTATUS=sweep, heading 12.0"));
    EXPECT_FALSE(n.notify("WATCHDOG=1"));
    EXPECT_EQ(socket_.receive(2s), "READY=1\nSTATUS=sweep, heading 12.0");
    EXPECT_EQ(socket_.receive(2s), "WATCHDOG=1");
}

TEST_F(SystemdNotifierTest, WithoutNotifySocketItIsInactiveAndSendsNothing) {
    notify_.set(std::nullopt);
    usec_.set("30000000");
    const auto n = SystemdNotifier::from_environment();
    EXPECT_FALSE(n.active());
    EXPECT_FALSE(n.watchdog_interval()) << "no watchdog without a service manager";
    EXPECT_FALSE(n.notify("READY=1"));
    EXPECT_FALSE(socket_.receive(100ms));
}

TEST_F(SystemdNotifierTest, WatchdogUsecIsTheIntervalWhenThePidIsUnsetOrOurs) {
    usec_.set("30000000");
    EXPECT_EQ(SystemdNotifier::from_environment().watchdog_interval(), 30s);
    pid_.set(std::to_string(::getpid()));
    EXPECT_EQ(SystemdNotifier::from_environment().watchdog_interval(), 30s);
}

TEST_F(SystemdNotifierTest, AWatchdogMeantForAnotherProcessIsNotOurs) {
    usec_.set("30000000");
    pid_.set(std::to_string(::getpid() + 1));
    EXPECT_FALSE(SystemdNotifier::from_environment().watchdog_interval());
}

TEST_F(SystemdNotifierTest, ASocketThatIsGoneIsAnErrorNotACrash) {
    notify_.set((dir_.path() / "no-such.sock").string());
    const auto n = SystemdNotifier::from_environment();
    const auto error = n.notify("WATCHDOG=1");
    ASSERT_TRUE(error);
    EXPECT_EQ(error->rfind("sd_notify: ", 0), 0u) << *error;
}

}  // namespace
}  // namespace fg
