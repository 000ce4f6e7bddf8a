// Black-box: `firegimbal --check-config` refuses exactly what start-up refuses
// (issue 9 item 10). Each configuration below is one the daemon cannot start
// with; both runs must exit 78 (EX_CONFIG) with the same message, which names
// the key and, where it came from the file, the line.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

struct Case {
    std::string name;
    std::string body;      ///< appended to the base config, in its [mqtt] section
    std::string expected;  ///< a part of the message; "@" stands for the test's folder
    bool sim = true;       ///< run with --sim
    std::string root = "@/images";
};

// gtest names a failing case by this, not by the struct's bytes.
void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name;
}

std::string with_folder(std::string s, const fs::path& dir) {
    for (auto at = s.find('@'); at != std::string::npos; at = s.find('@'))
        s.replace(at, 1, dir.string());
    return s;
}

class CheckConfigE2E : public ::testing::TestWithParam<Case> {
  protected:
    fs::path ini() const { return dir_.path() / "tower.ini"; }

    std::string base() const {
        return "[storage]\nroot = " + with_folder(GetParam().root, dir_.path()) +
               "\n[mqtt]\nuri = tcp://127.0.0.1:1\n";
    }

    // Runs the daemon with `extra` flags; the exit code and everything it printed.
    std::pair<std::optional<int>, std::string> run(const std::vector<std::string>& extra) {
        const fs::path log = dir_.path() / ("run" + std::to_string(++runs_) + ".log");
        std::vector<std::string> argv = {bin_path("firegimbal"), "-c", ini().string()};
        if (GetParam().sim) argv.push_back("--sim");
        argv.insert(argv.end(), extra.begin(), extra.end());
        auto p = Process::spawn(argv, log);
        auto code = p.wait_exit(15s);
        if (!code) p.signal(SIGKILL);  // it started: the check let a bad config through
        return {code, read_file(log)};
    }

    TempDir dir_;
    int runs_ = 0;
};

TEST_P(CheckConfigE2E, CheckConfigRefusesWhatStartUpRefusesWithTheSameMessage) {
    const Case& c = GetParam();
    write_file(dir_.path() / "not-a-folder", "a file\n");
    write_file(ini(), base() + with_folder(c.body, dir_.path()));
    const std::string expected = with_folder(c.expected, dir_.path());

    const auto [start_code, start_log] = run({});
    const auto [check_code, check_log] = run({"--check-config"});
    EXPECT_EQ(start_code, 78) << start_log;
    EXPECT_EQ(check_code, 78) << check_log;
    EXPECT_NE(start_log.find(expected), std::string::npos) << start_log;
    EXPECT_EQ(check_log, start_log);
}

INSTANTIATE_TEST_SUITE_P(
    Refused, CheckConfigE2E,
    ::testing::Values(
        Case{"AravisWithoutDeviceId", "[camera.RGB]\nbackend = aravis\n",
             "tower.ini:6: [camera.RGB] backend = aravis requires device_id"},
        Case{"AravisIdWithoutDiscovery", "[camera.RGB]\nbackend = aravis\ndevice_id = Fake_1\n",
             "tower.ini:7: [camera.RGB] device_id = 'Fake_1' is not an IPv4 address"},
        Case{"StopTimeoutNotLongerThanStopDelay",
             "[motion]\nstop_delay_ms = 5000\nstop_timeout_s = 2\n",
             "tower.ini:7: [motion] stop_timeout_s = 2 s must be longer than stop_delay_ms"},
        Case{"StorageRootUnderAFile", "",
             "tower.ini:2: [storage] root = '@/not-a-folder/images': cannot create a folder", true,
             "@/not-a-folder/images"},
        Case{"UnreadablePasswordFile", "password_file = @/no-such-password\n",
             "tower.ini:5: [mqtt] password_file = '@/no-such-password': cannot be read"},
        Case{"OutboxDirUnderAFile", "outbox_dir = @/not-a-folder/outbox\n",
             "tower.ini:5: [mqtt] outbox_dir = '@/not-a-folder/outbox': cannot create a folder"},
        Case{"ReconnectMinAboveMax", "reconnect_min_s = 20\nreconnect_max_s = 10\n",
             "tower.ini:5: [mqtt] reconnect_min_s = 20 must not exceed reconnect_max_s = 10"},
        Case{"NoCameraWithoutSim", "", "no [camera.NAME] section", false},
        Case{"HeadingsPlanWithoutStops", "[sweep]\nplan = headings\n",
             "tower.ini:6: [sweep] plan = headings needs stops"}),
    [](const ::testing::TestParamInfo<Case>& p) { return p.param.name; });

// Every problem of a configuration is listed in one run, each on its own line.
TEST(CheckConfigAll, EveryProblemIsListedInOneRun) {
    TempDir dir;
    write_file(dir.path() / "tower.ini",
               "[storage]\nroot = " + (dir.path() / "images").string() +
                   "\n[mqtt]\nuri = tcp://127.0.0.1:1\npassword_file = /no/such/file\n"
                   "[camera.RGB]\nbackend = aravis\n[camera.NIR]\nbackend = aravis\n");
    auto p = Process::spawn(
        {bin_path("firegimbal"), "--check-config", "-c", (dir.path() / "tower.ini").string()},
        dir.path() / "log");
    EXPECT_EQ(p.wait_exit(15s), 78);
    const std::string log = read_file(dir.path() / "log");
    EXPECT_NE(log.find("tower.ini:7: [camera.RGB] backend = aravis requires device_id"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("tower.ini:9: [camera.NIR] backend = aravis requires device_id"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("tower.ini:5: [mqtt] password_file = '/no/such/file': cannot be read"),
              std::string::npos)
        << log;
}

}  // namespace
}  // namespace fg::test
