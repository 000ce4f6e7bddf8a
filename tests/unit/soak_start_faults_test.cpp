// fg-soak's five later fault kinds (telemetry_flood, camera_lossy, broker_down_restart,
// camera_absent_start, term_homing; tools/soak, docs/reliability.md, Soak) in their pure
// parts: names and rounds, which soaks get the GigE camera, what Status, the log and the
// image names must show, the report's kinds not injected, and the simulator's
// `flood on|off` line.
#include <gtest/gtest.h>

#include "sim/sim_faults.hpp"
#include "tools/soak/camera_evidence.hpp"
#include "tools/soak/fault_schedule.hpp"
#include "tools/soak/restart_evidence.hpp"
#include "tools/soak/serial_evidence.hpp"
#include "tools/soak/soak_options.hpp"
#include "tools/soak/soak_report.hpp"

namespace fg::soak {
namespace {

using nlohmann::json;

const std::vector<std::pair<FaultKind, std::string>> kLater{
    {FaultKind::TelemetryFlood, "telemetry_flood"},
    {FaultKind::CameraLossy, "camera_lossy"},
    {FaultKind::BrokerDownRestart, "broker_down_restart"},
    {FaultKind::CameraAbsentStart, "camera_absent_start"},
    {FaultKind::TermHoming, "term_homing"}};

TEST(FaultSchedule, TheFiveLaterKindsAreNamedAndInEveryDefaultRound) {
    const ScheduleSettings s;
    ASSERT_EQ(s.kinds.size(), 20u);
    const auto plan = plan_faults(3, s, s.kinds.size() * 2);
    for (const auto& [kind, name] : kLater) {
        EXPECT_EQ(fault_name(kind), name);
        EXPECT_EQ(parse_fault_list(name), std::vector<FaultKind>{kind});
        for (std::size_t round = 0; round < 2; ++round) {
            int n = 0;
            for (std::size_t i = 0; i < s.kinds.size(); ++i)
                n += plan[round * s.kinds.size() + i].kind == kind;
            EXPECT_EQ(n, 1) << name << " in round " << round;
        }
    }
}

TEST(SoakOptionsParse, EachGigeCameraFaultAloneGetsTheGigeCameraAndTheOthersDoNot) {
    for (const char* kind : {"camera_killed", "camera_lossy", "camera_absent_start"})
        EXPECT_TRUE(wants_gige(parse_soak_args({"--faults", kind}))) << kind;
    EXPECT_FALSE(wants_gige(
        parse_soak_args({"--faults", "telemetry_flood,broker_down_restart,term_homing"})));
}

TEST(SerialEvidence, AFloodShowsOnlyWithFiveHundredMoreLinesThanBefore) {
    const TelemetryCount before{1000, 3};
    const auto status = [](long long lines) {
        return json{{"counters", {{"telemetry_lines", lines}, {"telemetry_rejected", 3}}}};
    };
    EXPECT_FALSE(shows_flood(status(1000 + kFloodLinesSeen - 1), before));
    EXPECT_TRUE(shows_flood(status(1000 + kFloodLinesSeen), before));
    EXPECT_FALSE(shows_flood(json(nullptr), before)) << "no Status yet";
    EXPECT_EQ(telemetry_count(status(42)).lines, 42);
    EXPECT_EQ(telemetry_count(status(42)).rejected, 3);
}

TEST(SerialEvidence, AFloodFailsWhenMoreThanOnePercentOfItsLinesWereRejected) {
    const TelemetryCount before{100, 0};
    EXPECT_EQ(flood_failure(before, {1100, 10}), "") << "1 % is allowed";
    const auto why = flood_failure(before, {1100, 11});
    EXPECT_NE(why.find("11 of 1000 lines rejected"), std::string::npos) << why;
    EXPECT_EQ(flood_summary(before, {1100, 4}), "telemetry_lines +1000, telemetry_rejected +4");
}

json gige(bool online, int reopens, int incomplete, int timeouts, int delivered) {
    return {{"cameras_online", {{"GIGE", online}}},
            {"camera_counters",
             {{"GIGE",
               {{"reopens", reopens},
                {"frames_incomplete", incomplete},
                {"frame_timeouts", timeouts},
                {"frames_delivered", delivered}}}}}};
}

TEST(CameraEvidence, LossyFramesCountOnlyTheFramesLostAfterTheReopen) {
    EXPECT_EQ(camera_frames_lost(gige(true, 0, 2, 3, 0), "GIGE"), 5);
    EXPECT_EQ(camera_frames_lost(gige(true, 0, 2, 3, 0), "RGB"), 0) << "another camera";
    LossyFramesEvidence e("GIGE", 1);
    e.on_status(gige(true, 1, 0, 9, 4));
    EXPECT_FALSE(e.complete()) << "not reopened yet: the timeouts of the restart itself";
    EXPECT_EQ(e.summary(), "not reopened");
    e.on_status(gige(true, 2, 0, 9, 4));
    EXPECT_FALSE(e.complete()) << "reopened, nothing lost since";
    e.on_status(gige(true, 2, 3, 10, 7));
    EXPECT_TRUE(e.complete());
    EXPECT_NE(e.summary().find("reopens 1 -> 2"), std::string::npos) << e.summary();
    EXPECT_NE(e.summary().find("frames_incomplete +3, frame_timeouts +1"), std::string::npos)
        << e.summary();
}

TEST(CameraEvidence, AFailedOpenShowsOnlyOfflineWithAnOpenFailureCounted) {
    json s = gige(false, 0, 0, 0, 0);
    EXPECT_FALSE(shows_open_failed(s, "GIGE")) << "still opening";
    s["camera_counters"]["GIGE"]["open_failures"] = 1;
    EXPECT_TRUE(shows_open_failed(s, "GIGE"));
    s["cameras_online"]["GIGE"] = true;
    EXPECT_FALSE(shows_open_failed(s, "GIGE"));
}

TEST(CameraEvidence, ACameraDeliversOnlyOnlineWithAFrameDelivered) {
    EXPECT_TRUE(shows_camera_delivering(gige(true, 0, 0, 0, 1), "GIGE"));
    EXPECT_FALSE(shows_camera_delivering(gige(true, 0, 0, 0, 0), "GIGE"));
    EXPECT_FALSE(shows_camera_delivering(gige(false, 0, 0, 0, 4), "GIGE"));
}

TEST(RestartEvidence, TheHomingWaitShowsOnlyWhileActiveWithAWaitUntil) {
    EXPECT_TRUE(shows_homing_wait({{"homing", {{"active", true}, {"wait_until", 1765572000123}}}}));
    EXPECT_FALSE(shows_homing_wait({{"homing", {{"active", true}, {"wait_until", nullptr}}}}));
    EXPECT_FALSE(shows_homing_wait({{"homing", {{"active", false}, {"wait_until", 17}}}}));
    EXPECT_FALSE(shows_homing_wait({{"mode", "sweep"}}));
}

TEST(RestartEvidence, HomingsCancelledCountsEachCancelledLine) {
    EXPECT_EQ(homings_cancelled("a\n[info] homing: cancelled\nb\n[info] homing: cancelled\n"), 2u);
    EXPECT_EQ(homings_cancelled("[info] homing: done\n"), 0u);
}

TEST(RestartEvidence, ImagesSinceCountsOnlyImagesNamedAtOrAfterTheTime) {
    const std::set<std::string> ids{"T01/RGB/1000.jxl", "T01/RGB/2000.jxl", "T01/NIR/2500.jxl",
                                    "T01/NIR/notanumber.jxl", "T01/NIR/3000.png"};
    EXPECT_EQ(images_since(ids, 2000), 2u);
    EXPECT_EQ(images_since(ids, 2001), 1u);
    EXPECT_EQ(images_since(ids, 5000), 0u);
}

TEST(SoakReportFormat, TheKindsNotInjectedAreListedOrEveryKindIsSaid) {
    SoakReport r;
    EXPECT_NE(to_markdown(r).find("| faults injected | 0 (every enabled kind) |"),
              std::string::npos);
    r.not_injected = {"camera_lossy", "term_homing"};
    EXPECT_NE(to_markdown(r).find("not injected (the soak ended first): camera_lossy, term_homing"),
              std::string::npos)
        << to_markdown(r);
    EXPECT_EQ(to_json(r)["not_injected"], json({"camera_lossy", "term_homing"}));
}

TEST(SimFaultLine, FloodOnAndOffSetTheFloodAndClearEndsIt) {
    SimFaults f;
    EXPECT_FALSE(apply_fault_line("flood on", f));
    EXPECT_TRUE(f.flood);
    EXPECT_FALSE(apply_fault_line("clear", f));
    EXPECT_FALSE(f.flood);
    const auto error = apply_fault_line("flood 2000", f);
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("flood on|off"), std::string::npos) << *error;
    EXPECT_EQ(f, SimFaults{});
}

}  // namespace
}  // namespace fg::soak
