// fg-soak's camera_killed fault (the fake GigE camera SIGKILLed while streaming and
// started again; tools/soak, docs/reliability.md, Soak) in its pure parts: its place in
// the schedule, which soaks get the GigE camera at all, and what Status must show.
#include <gtest/gtest.h>

#include "tools/soak/camera_evidence.hpp"
#include "tools/soak/fault_schedule.hpp"
#include "tools/soak/soak_options.hpp"

namespace fg::soak {

namespace {

using nlohmann::json;

json status(bool online, int reopens, const json& reason) {
    return {{"cameras_online", {{"RGB", true}, {"GIGE", online}}},
            {"camera_counters", {{"GIGE", {{"reopens", reopens}, {"state_reason", reason}}}}}};
}

TEST(FaultSchedule, TheCameraKilledFaultIsInEveryDefaultRoundAndNamedCameraKilled) {
    const ScheduleSettings s;
    const auto plan = plan_faults(9, s, s.kinds.size() * 2);
    for (std::size_t round = 0; round < 2; ++round) {
        int n = 0;
        for (std::size_t i = 0; i < s.kinds.size(); ++i)
            n += plan[round * s.kinds.size() + i].kind == FaultKind::CameraKilled;
        EXPECT_EQ(n, 1) << "round " << round;
    }
    EXPECT_EQ(fault_name(FaultKind::CameraKilled), "camera_killed");
    EXPECT_EQ(parse_fault_list("camera_killed"), std::vector<FaultKind>{FaultKind::CameraKilled});
}

TEST(SoakOptionsParse, OnlyASoakWithTheCameraKilledFaultGetsTheGigeCamera) {
    EXPECT_TRUE(wants_gige(parse_soak_args({}))) << "every kind by default";
    EXPECT_TRUE(wants_gige(parse_soak_args({"--faults", "serial_removed,camera_killed"})));
    EXPECT_FALSE(wants_gige(parse_soak_args({"--faults", "camera_off,serial_removed"})));
}

TEST(CameraEvidence, OnlineReopensAndTheReasonAreReadForTheNamedCamera) {
    const json s = status(false, 2, "camera GIGE lost: software trigger failed");
    EXPECT_EQ(camera_online(s, "GIGE"), false);
    EXPECT_EQ(camera_online(s, "RGB"), true);
    EXPECT_EQ(camera_online(s, "NIR"), std::nullopt) << "not configured";
    EXPECT_EQ(camera_reopens(s, "GIGE"), 2);
    EXPECT_EQ(camera_reopens(s, "RGB"), 0) << "no counters: 0";
    EXPECT_EQ(camera_state_reason(s, "GIGE"), "camera GIGE lost: software trigger failed");
    EXPECT_EQ(camera_state_reason(status(true, 2, nullptr), "GIGE"), "");
    EXPECT_EQ(camera_online(json::array(), "GIGE"), std::nullopt);
}

TEST(CameraEvidence, TheReopenShowsOnlyOnlineWithMoreReopensThanBefore) {
    EXPECT_TRUE(shows_camera_reopened(status(true, 3, nullptr), "GIGE", 2));
    EXPECT_FALSE(shows_camera_reopened(status(true, 2, nullptr), "GIGE", 2)) << "no new reopen";
    EXPECT_FALSE(shows_camera_reopened(status(false, 3, "lost"), "GIGE", 2)) << "offline";
}

}  // namespace
}  // namespace fg::soak
