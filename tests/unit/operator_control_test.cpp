// The operator's standing orders as a pure policy (core/operator_control.hpp).
// No clock: resume_after's timer is CaptureCycle's; here resume_due() stands for it.
#include "core/operator_control.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fg {
namespace {

OperatorControl sweeping() {
    return OperatorControl(OperatorSettings{});
}

// The mode a SetMode action asks for; fails the test for any other action.
control::SetMode set_mode(const ControlAction& a) {
    if (const auto* m = std::get_if<control::SetMode>(&a)) return *m;
    ADD_FAILURE() << "not a SetMode (action index " << a.index() << ")";
    return {ControlMode::Sweep, std::nullopt};
}

bool nothing(const ControlAction& a) {
    return std::holds_alternative<control::Nothing>(a);
}

std::string refusal(const ControlAction& a) {
    if (const auto* r = std::get_if<control::Refused>(&a)) return r->error;
    ADD_FAILURE() << "not refused (action index " << a.index() << ")";
    return {};
}

TEST(OperatorControl, StartsInTheConfiguredModeAndTarget) {
    EXPECT_EQ(sweeping().mode(), ControlMode::Sweep);
    const OperatorControl pointed(OperatorSettings{1, 42.0, {}});
    EXPECT_EQ(pointed.mode(), ControlMode::Point);
    EXPECT_EQ(pointed.target(), 42.0);
}

TEST(OperatorControl, AFreshControlCodeZeroAfterAPauseResumesTheSweep) {
    auto c = sweeping();
    EXPECT_EQ(set_mode(c.pause()).mode, ControlMode::Pause);
    const auto m = set_mode(c.on_control_code("0", false));
    EXPECT_EQ(m.mode, ControlMode::Sweep);
    EXPECT_EQ(c.mode(), ControlMode::Sweep);
}

TEST(OperatorControl, AFreshTargetHdgWithTheSameHeadingPointsAgainAfterResumeAfter) {
    auto c = sweeping();
    set_mode(c.on_control_code("1", false));
    EXPECT_EQ(set_mode(c.on_target_heading("200", false)).mode, ControlMode::Point);
    c.resume_due();
    EXPECT_EQ(c.mode(), ControlMode::Sweep);
    const auto m = set_mode(c.on_target_heading("200", false));
    EXPECT_EQ(m.mode, ControlMode::Point);
    EXPECT_EQ(m.target, 200.0);
}

TEST(OperatorControl, AFreshControlCodeOneAfterResumeAfterPointsAgain) {
    OperatorControl c(OperatorSettings{1, 90.0, {}});
    c.resume_due();
    EXPECT_EQ(set_mode(c.on_control_code("1", false)).mode, ControlMode::Point);
}

TEST(OperatorControl, TheRetainedRedeliveryOfTheLastSeenPayloadIsIgnored) {
    auto c = sweeping();
    set_mode(c.on_control_code("1", false));
    set_mode(c.on_target_heading("45", false));
    EXPECT_EQ(set_mode(c.sweep()).mode, ControlMode::Sweep);
    // The broker replays both on reconnect: the later `sweep` stands.
    EXPECT_TRUE(nothing(c.on_control_code("1", true)));
    EXPECT_TRUE(nothing(c.on_target_heading("45", true)));
    EXPECT_EQ(c.mode(), ControlMode::Sweep);
}

TEST(OperatorControl, ARetainedRedeliveryDoesNotEndAPauseOrAResumedSweep) {
    auto c = sweeping();
    set_mode(c.on_control_code("0", false));
    set_mode(c.pause());
    EXPECT_TRUE(nothing(c.on_control_code("0", true)));
    EXPECT_EQ(c.mode(), ControlMode::Pause);

    OperatorControl p(OperatorSettings{});
    set_mode(p.on_control_code("1", false));
    set_mode(p.on_target_heading("10", false));
    p.resume_due();
    EXPECT_TRUE(nothing(p.on_target_heading("10", true)));
    EXPECT_EQ(p.mode(), ControlMode::Sweep);
}

TEST(OperatorControl, ARetainedStandingOrderAlreadyInForceStartsNothing) {
    OperatorControl c(OperatorSettings{1, 45.0, {}});
    EXPECT_TRUE(nothing(c.on_control_code("1", true)));
    EXPECT_TRUE(nothing(c.on_target_heading("45", true)));
    EXPECT_EQ(c.mode(), ControlMode::Point);
}

TEST(OperatorControl, ARetainedOrderNotSeenBeforeIsApplied) {
    auto c = sweeping();
    const auto m = set_mode(c.on_target_heading("45", true));
    EXPECT_EQ(m.target, 45.0);
    EXPECT_EQ(set_mode(c.on_control_code("1", true)).mode, ControlMode::Point);
}

TEST(OperatorControl, ATargetHdgDoesNotEndAPause) {
    auto c = sweeping();
    set_mode(c.pause());
    EXPECT_EQ(set_mode(c.on_target_heading("30", false)).mode, ControlMode::Pause);
    EXPECT_EQ(set_mode(c.point(30.0)).mode, ControlMode::Point);
}

TEST(OperatorControl, PointAndSweepEndAPause) {
    auto c = sweeping();
    set_mode(c.pause());
    EXPECT_EQ(set_mode(c.point(12.5)).mode, ControlMode::Point);
    EXPECT_EQ(c.target(), 12.5);
    set_mode(c.pause());
    EXPECT_EQ(set_mode(c.sweep()).mode, ControlMode::Sweep);
}

TEST(OperatorControl, BadPayloadsAreRefusedAndChangeNothing) {
    OperatorControl c(OperatorSettings{1, 45.0, {}});
    EXPECT_NE(refusal(c.on_control_code("2", false)).find("ControlCode"), std::string::npos);
    EXPECT_NE(refusal(c.on_target_heading("360", false)).find("out of range"), std::string::npos);
    EXPECT_EQ(c.mode(), ControlMode::Point);
    EXPECT_EQ(c.target(), 45.0);
}

TEST(OperatorControl, PointRefusesAHeadingOutsideZeroTo360AndChangesNothing) {
    auto c = sweeping();
    for (double h : {-0.5, 360.0, std::nan("")}) {
        EXPECT_NE(refusal(c.point(h)).find("allowed a number of degrees in [0, 360)"),
                  std::string::npos)
            << h;
    }
    EXPECT_EQ(c.mode(), ControlMode::Sweep);
    EXPECT_EQ(c.target(), std::nullopt);
}

TEST(OperatorControl, HeadingsBeyondTheCableLimitAreRefusedFromEverySource) {
    TravelSettings limited{Travel::Limited, 20.0, 340.0};
    OperatorControl c(OperatorSettings{0, std::nullopt, limited});
    EXPECT_NE(refusal(c.point(5.0)).find("cable limit"), std::string::npos);
    EXPECT_NE(refusal(c.on_target_heading("5", false)).find("TargetHDG '5' refused"),
              std::string::npos);
    EXPECT_EQ(c.target(), std::nullopt);
    EXPECT_EQ(set_mode(c.point(200.0)).target, 200.0);
}

TEST(OperatorControl, CaptureAndInitAreRefusedWhileHoming) {
    auto c = sweeping();
    EXPECT_TRUE(std::holds_alternative<control::CaptureNow>(c.capture()));
    EXPECT_TRUE(std::holds_alternative<control::StartHoming>(c.init()));
    c.homing_started();
    EXPECT_EQ(refusal(c.capture()), "homing in progress: capture after it");
    EXPECT_EQ(refusal(c.init()), "homing is already running");
    c.homing_finished();
    EXPECT_TRUE(std::holds_alternative<control::CaptureNow>(c.capture()));
}

TEST(OperatorControl, StatusSaysPauseWhileHomingWhateverTheCycleMode) {
    auto c = sweeping();
    EXPECT_STREQ(c.status_mode(ControlMode::Sweep), "sweep");
    c.homing_started();
    EXPECT_STREQ(c.status_mode(ControlMode::Sweep), "pause");
    c.homing_finished();
    EXPECT_STREQ(c.status_mode(ControlMode::Point), "point");
}

}  // namespace
}  // namespace fg
