// fg-soak's five later fault kinds end to end (docs/reliability.md, Soak): a short soak
// with only telemetry_flood, camera_lossy, broker_down_restart, camera_absent_start and
// term_homing, against the real daemon (`firegimbal --sim` with a fake GigE camera,
// `arv-fake-gv-camera-0.8`, beside its sim cameras), a real mosquitto and a private
// tmpfs, all in the network namespace fg-soak enters itself. Each kind must have been
// injected, recovered and left its evidence in the report, and every image announced.

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
using Json = nlohmann::json;

TEST(SoakStartFaults, EachOfTheFiveRecoversWithItsEvidenceAndNoImageIsLost) {
    TempDir out("fg-soak-start");
    auto soak = Process::spawn(
        {bin_path("fg-soak"), "--duration", "45s", "--seed", "3", "--gap", "2-3", "--hold", "1-2",
         "--faults",
         "telemetry_flood,camera_lossy,broker_down_restart,camera_absent_start,term_homing",
         "--out", out.path().string()},
        out.path() / "fg-soak.log");
    const auto code = soak.wait_exit(400s);
    const std::string log = read_file(out.path() / "fg-soak.log");
    ASSERT_EQ(code, 0) << log;
    const Json r = Json::parse(read_file(out.path() / "report.json"));
    EXPECT_EQ(r["passed"], true) << log;
    EXPECT_TRUE(r["not_injected"].empty()) << r["not_injected"].dump() << "\n" << log;
    // What each kind's evidence must say (tools/soak/soak_faults*.cpp).
    const std::map<std::string, std::vector<std::string>> expected{
        {"telemetry_flood", {"during the flood: telemetry_lines +"}},
        {"camera_lossy",
         {"losing 100/1000 packets: reopened", "after the reopen: frames_incomplete +",
          "; restarted without loss, after: ", "(the daemon reopened it)"}},
        {"broker_down_restart",
         {"SIGTERM in the outage: exit 0; started with the broker down,",
          "saved before the broker came back"}},
        {"camera_absent_start",
         {"started without it: cameras_online.GIGE false, state_reason \"",
          "after it came: online, delivering"}},
        {"term_homing", {"SIGTERM in the homing wait: exit after", "\"homing: cancelled\" logged"}},
    };
    std::map<std::string, int> seen;
    for (const auto& f : r["faults"]) {
        const std::string kind = f["kind"];
        ++seen[kind];
        EXPECT_FALSE(f["recovery_s"].is_null()) << f.dump();
        const std::string e = f["evidence"].is_string() ? f["evidence"].get<std::string>() : "";
        ASSERT_TRUE(expected.contains(kind)) << kind;
        for (const auto& part : expected.at(kind))
            EXPECT_NE(e.find(part), std::string::npos) << kind << ": " << e;
    }
    for (const auto& [kind, parts] : expected)
        EXPECT_GE(seen[kind], 1) << kind << "\n" << log;
    EXPECT_TRUE(r["files_without_event"].empty()) << r.dump(2);
    EXPECT_TRUE(r["events_without_file"].empty()) << r.dump(2);
    EXPECT_GE(r["files_by_camera"].value("GIGE", 0), 1) << r.dump(2);
}

}  // namespace
}  // namespace fg::test
