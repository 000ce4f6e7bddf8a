// Black-box (issue 10 items 6 and 7): the real `firegimbal --sim` and a real
// mosquitto. SIGHUP re-reads the file: a valid change applies its live keys
// and names the restart-only ones in Status; an invalid file is refused with
// the start-up message and capture goes on with the running configuration.
// The Prometheus textfile is checked by the real `promtool check metrics`
// (Debian package prometheus) and against the Status published with it.

#include <gtest/gtest.h>

#include <csignal>
#include <map>
#include <sstream>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

class ReloadE2E : public TowerTest {
  protected:
    void hup_with_file() {
        write_file(tower_.config_path(), tower_.config().ini());
        probe_.clear();
        tower_.process().signal(SIGHUP);
    }
};

std::uint64_t counter(const Json& s, const char* name) {
    return s.at("counters").at(name).get<std::uint64_t>();
}

TEST_F(ReloadE2E, AValidChangedFileAppliesLiveKeysAndNamesTheRestartOnlyOnes) {
    tower_.config().set("capture", "interval_s", 3600LL);  // one cycle, then an hour's wait
    tower_.start();
    auto first = wait_status(
        probe_, [](const Json& s) { return counter(s, "cycles_completed") == 1; }, 30s);
    ASSERT_TRUE(first) << tower_.log();

    tower_.config().set("capture", "interval_s", 0LL);
    tower_.config().set("sweep", "plan", "headings").set("sweep", "headings", "90, 270");
    tower_.config().set("serial", "baud", 9600LL);
    hup_with_file();
    auto reloaded = wait_status(
        probe_,
        [](const Json& s) {
            return s.at("reload").at("reloads") == 1 && counter(s, "cycles_completed") >= 3;
        },
        30s);
    ASSERT_TRUE(reloaded) << "the new interval did not start cycles\n" << tower_.log();
    EXPECT_EQ(reloaded->at("sweep").at("plan"), "headings") << reloaded->dump();
    EXPECT_EQ(reloaded->at("reload").at("restart_needed"), Json::array({"serial.baud"}));
    EXPECT_TRUE(reloaded->at("reload").at("last_error").is_null());
    EXPECT_TRUE(tower_.log_shows("reload: changed but applied only after a restart: serial.baud"));
    auto ev = wait_event(probe_, [](const Json& e) { return e.at("heading") == 2700; });
    EXPECT_TRUE(ev) << "no capture at a heading of the new plan\n" << tower_.log();
    tower_.stop();
}

TEST_F(ReloadE2E, AnInvalidFileIsRefusedWithTheStartUpMessageAndCaptureGoesOn) {
    tower_.start();
    ASSERT_TRUE(wait_event(probe_, [](const Json&) { return true; })) << tower_.log();
    tower_.config().set("capture", "settle_frames", -1LL);
    hup_with_file();
    auto refused =
        wait_status(probe_, [](const Json& s) { return s.at("reload").at("failures") == 1; });
    ASSERT_TRUE(refused) << tower_.log();
    const std::string error = refused->at("reload").at("last_error").get<std::string>();
    EXPECT_NE(error.find("[capture] settle_frames = '-1': must be an integer in [0, 100]"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find(tower_.config_path().string() + ":"), std::string::npos) << error;
    EXPECT_NE(refused->at("last_error").get<std::string>().find("reload rejected"),
              std::string::npos);
    EXPECT_TRUE(tower_.log_shows("reload: configuration error: " + tower_.config_path().string()));
    // Still capturing with the running configuration.
    const std::uint64_t saved = counter(*refused, "frames_saved");
    auto later = wait_status(
        probe_, [&](const Json& s) { return counter(s, "frames_saved") > saved + 2; }, 30s);
    EXPECT_TRUE(later) << tower_.log();
    tower_.stop();
}

class MetricsE2E : public TowerTest {};

// "name{labels} value" lines -> value, by "name{labels}".
std::map<std::string, double> samples(const std::string& text) {
    std::map<std::string, double> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto space = line.rfind(' ');
        out[line.substr(0, space)] = std::stod(line.substr(space + 1));
    }
    return out;
}

TEST_F(MetricsE2E, TheTextfilePassesPromtoolAndMatchesTheStatusPublishedWithIt) {
    const auto path = dir_.path() / "textfile" / "firegimbal.prom";
    tower_.config().set("metrics", "textfile", path.string());
    tower_.start();
    ASSERT_TRUE(wait_event(probe_, [](const Json&) { return true; })) << tower_.log();
    ASSERT_TRUE(wait_status(
        probe_, [&](const Json&) { return std::filesystem::exists(path); }, 15s))
        << tower_.log();
    std::filesystem::copy_file(path, dir_.path() / "snapshot.prom");
    const std::string text = read_file(dir_.path() / "snapshot.prom");

    Process promtool = Process::spawn(
        {"/bin/sh", "-c",
         "promtool check metrics < '" + (dir_.path() / "snapshot.prom").string() + "'"},
        dir_.path() / "promtool.log");
    EXPECT_EQ(promtool.wait_exit(30s), 0) << read_file(dir_.path() / "promtool.log") << text;

    const auto m = samples(text);
    const std::string tower = "{tower=\"T01\"}";
    ASSERT_TRUE(m.contains("firegimbal_uptime_seconds" + tower)) << text;
    const double uptime = m.at("firegimbal_uptime_seconds" + tower);
    auto s = wait_status(
        probe_, [&](const Json& j) { return j.at("uptime_s").get<double>() == uptime; }, 15s);
    ASSERT_TRUE(s) << "no Status with uptime_s " << uptime << "\n" << text;
    for (const char* c :
         {"frames_saved", "cycles_completed", "telemetry_lines", "events_published"})
        EXPECT_EQ(m.at(std::string("firegimbal_") + c + "_total" + tower),
                  static_cast<double>(counter(*s, c)))
            << c;
    EXPECT_EQ(m.at("firegimbal_camera_online{tower=\"T01\",camera=\"RGB\"}"), 1.0);
    EXPECT_EQ(m.at("firegimbal_clock_trusted" + tower), 1.0);
    tower_.stop();
}

TEST_F(MetricsE2E, AnUnwritableTextfileIsAStatusErrorAndCaptureGoesOn) {
    const auto blocker = dir_.path() / "not-a-folder";
    write_file(blocker, "x");
    tower_.config().set("metrics", "textfile", (blocker / "firegimbal.prom").string());
    tower_.start();
    auto s = wait_status(
        probe_, [](const Json& j) { return !j.at("metrics").at("last_error").is_null(); }, 15s);
    ASSERT_TRUE(s) << tower_.log();
    const std::string error = s->at("metrics").at("last_error").get<std::string>();
    EXPECT_NE(error.find(blocker.string()), std::string::npos) << error;
    EXPECT_TRUE(wait_event(probe_, [](const Json&) { return true; })) << tower_.log();
    EXPECT_EQ(read_file(blocker), "x");
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
