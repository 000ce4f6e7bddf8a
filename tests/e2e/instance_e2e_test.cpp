// Black-box: one daemon per storage root and per serial port (issue 10 item 2).
// A second `firegimbal` on the same root, or on the same serial port (a real
// pty from firegimbal-sim), exits 75 (EX_TEMPFAIL) with a message naming the
// lock and the pid that holds it, and the first keeps capturing.

#include <gtest/gtest.h>
#include <sysexits.h>

#include <filesystem>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class InstanceE2E : public TowerTest {
  protected:
    void TearDown() override {
        if (tower_.process().running()) tower_.stop();
    }

    /// A second daemon on `config` (an INI file); returns its exit code (nullopt: still
    /// running after 20 s) and leaves its output in second_log().
    std::optional<int> run_second(const fs::path& config, bool sim) {
        std::vector<std::string> argv = {bin_path("firegimbal"), "-c", config.string()};
        if (sim) argv.push_back("--sim");
        Process second = Process::spawn(argv, second_log());
        return second.wait_exit(20s);
    }
    fs::path second_log() const { return dir_.path() / "second.log"; }

    /// The first daemon still captures: a CamEvent from now on.
    void expect_first_keeps_capturing() {
        probe_.clear();
        EXPECT_TRUE(wait_event(
            probe_, [](const Json&) { return true; }, 30s))
            << "the first daemon stopped capturing\n"
            << tower_.log();
        EXPECT_TRUE(tower_.process().running());
    }
};

TEST_F(InstanceE2E, ASecondDaemonOnTheSameStorageRootExits75NamingTheLockAndTheFirstGoesOn) {
    tower_.start();
    ASSERT_TRUE(wait_event(
        probe_, [](const Json&) { return true; }, 30s))
        << tower_.log();

    EXPECT_EQ(run_second(tower_.config_path(), true), EX_TEMPFAIL) << read_file(second_log());
    const std::string said = read_file(second_log());
    const std::string lock = (tower_.storage() / ".firegimbal.lock").string();
    EXPECT_NE(said.find(lock), std::string::npos) << said;
    EXPECT_NE(said.find("pid " + std::to_string(tower_.process().pid())), std::string::npos)
        << said;
    EXPECT_EQ(read_file(lock).substr(0, std::to_string(tower_.process().pid()).size()),
              std::to_string(tower_.process().pid()));
    expect_first_keeps_capturing();
}

TEST_F(InstanceE2E, CheckConfigTakesNoLockSoItRunsBesideTheDaemon) {
    tower_.start();
    ASSERT_TRUE(wait_online(probe_)) << tower_.log();
    Process check = Process::spawn(
        {bin_path("firegimbal"), "--sim", "--check-config", "-c", tower_.config_path().string()},
        second_log());
    EXPECT_EQ(check.wait_exit(20s), 0) << read_file(second_log());
    EXPECT_NE(read_file(second_log()).find("configuration OK"), std::string::npos);
}

TEST_F(InstanceE2E, ASecondDaemonOnTheSameSerialPortExits75NamingThePidAndTheFirstGoesOn) {
    const fs::path tty = dir_.path() / "ttySIM";
    Process sim = Process::spawn({bin_path("firegimbal-sim"), "--link", tty.string()},
                                 dir_.path() / "sim.log");
    ASSERT_TRUE(wait_until([&] { return fs::is_symlink(tty); }, 10s));
    TowerConfig& c = tower_.config();
    c.remove_section("sim").set("serial", "device", tty.string());
    c.cameras({"RGB"}, 64, 48).set("camera.RGB", "backend", "sim");
    tower_.start(TowerUnderTest::Launch().no_sim());
    ASSERT_TRUE(wait_event(
        probe_, [](const Json&) { return true; }, 30s))
        << tower_.log();

    // Another root and outbox: only the port is shared.
    TowerConfig other = c;
    other.set("storage", "root", (dir_.path() / "other-images").string());
    other.set("tower", "name", "T02");
    const fs::path other_ini = dir_.path() / "other.ini";
    write_file(other_ini, other.ini());
    EXPECT_EQ(run_second(other_ini, false), EX_TEMPFAIL) << read_file(second_log());
    const std::string said = read_file(second_log());
    EXPECT_NE(said.find(tty.string()), std::string::npos) << said;
    EXPECT_NE(said.find("pid " + std::to_string(tower_.process().pid())), std::string::npos)
        << said;
    expect_first_keeps_capturing();
}

}  // namespace
}  // namespace fg::test
