// fg-soak's camera_killed fault end to end (docs/reliability.md, Soak): a short soak with
// only that fault, against the real daemon (`firegimbal --sim` with a fake GigE camera,
// `arv-fake-gv-camera-0.8`, beside its sim cameras), a real mosquitto and a private
// tmpfs, all in the network namespace fg-soak enters itself. Its report must show the
// camera offline with a reason while it was dead, the daemon's own reopen after (one
// daemon lifetime), and every image, the GigE camera's too, announced.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
using Json = nlohmann::json;

TEST(SoakCameraKilled, AGigeCameraKilledWhileStreamingIsReopenedByTheDaemonAndLosesNoImage) {
    TempDir out("fg-soak-camera");
    auto soak =
        Process::spawn({bin_path("fg-soak"), "--duration", "16s", "--seed", "5", "--gap", "2-3",
                        "--hold", "1-2", "--faults", "camera_killed", "--out", out.path().string()},
                       out.path() / "fg-soak.log");
    const auto code = soak.wait_exit(240s);
    const std::string log = read_file(out.path() / "fg-soak.log");
    ASSERT_EQ(code, 0) << log;
    const Json r = Json::parse(read_file(out.path() / "report.json"));
    EXPECT_EQ(r["passed"], true) << log;
    EXPECT_EQ(r["cameras"].back(), "GIGE");
    ASSERT_GE(r["faults"].size(), 1u) << log;
    for (const auto& f : r["faults"]) {
        EXPECT_EQ(f["kind"], "camera_killed");
        EXPECT_FALSE(f["recovery_s"].is_null()) << f.dump();
        const std::string e = f["evidence"].is_string() ? f["evidence"].get<std::string>() : "";
        EXPECT_NE(e.find("cameras_online.GIGE false, state_reason \"camera GIGE"),
                  std::string::npos)
            << e;
        EXPECT_NE(e.find("(the daemon reopened it)"), std::string::npos) << e;
    }
    ASSERT_EQ(r["lifetimes"].size(), 1u) << "the daemon must not have been restarted: " << log;
    EXPECT_TRUE(r["files_without_event"].empty()) << r.dump(2);
    EXPECT_TRUE(r["events_without_file"].empty()) << r.dump(2);
    // Every file has its CamEvent (above), so GIGE files prove its frames got through.
    EXPECT_GE(r["files_by_camera"].value("GIGE", 0), 1) << r.dump(2);
}

}  // namespace
}  // namespace fg::test
