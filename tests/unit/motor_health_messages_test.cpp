// MotorHealth's messages are built only when a fault or warning is raised (not for every
// good telemetry line), and then they carry the values of the line that raised them and
// the limits it broke.
#include <gtest/gtest.h>

#include <string>

#include "core/motor_health.hpp"
#include "tests/support/fake_time.hpp"
#include "tests/support/motor_health_fixtures.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
using test::at;

HealthSettings settings() {
    return test::health_limits();
}

MotorTelemetry good() {
    return test::healthy_line();
}

// The one message the line raised.
std::string raised_by(MotorTelemetry line) {
    MotorHealth h(settings(), at(0));
    const auto e = h.on_telemetry(line, at(10));
    for (const auto& ev : e)
        if (ev.kind == HealthEvent::Kind::FaultRaised ||
            ev.kind == HealthEvent::Kind::WarningRaised)
            return ev.message;
    return "";
}

TEST(MotorHealthMessages, AStallNamesTheLinesStallValue) {
    MotorTelemetry t = good();
    t.sgt_stat = 1;
    t.sgt_val = 417;
    EXPECT_NE(raised_by(t).find("sgt_val = 417"), std::string::npos) << raised_by(t);
}

TEST(MotorHealthMessages, ADeviationNamesTheLinesXerr) {
    MotorTelemetry t = good();
    t.deviation_warn = 1;
    t.Xerr = 37;
    EXPECT_NE(raised_by(t).find("Xerr = 37)"), std::string::npos) << raised_by(t);
}

TEST(MotorHealthMessages, APositionErrorNamesXerrAndTheLimit) {
    MotorTelemetry t = good();
    t.Xerr = -250;
    EXPECT_NE(raised_by(t).find("Xerr = -250 counts beyond xerr_max 100 at rest"),
              std::string::npos)
        << raised_by(t);
}

TEST(MotorHealthMessages, EnvironmentWarningsNameTheValueAndTheLimit) {
    MotorTelemetry hot = good();
    hot.temp = 61.25;
    EXPECT_NE(raised_by(hot).find("temperature 61.2 C above temp_max_c 50.0"), std::string::npos)
        << raised_by(hot);
    MotorTelemetry damp = good();
    damp.humid = 91.0;
    EXPECT_NE(raised_by(damp).find("humidity 91.0 % above humid_max_pct 80.0"), std::string::npos)
        << raised_by(damp);
    MotorTelemetry fan = good();
    fan.fan_pwm = 230;
    EXPECT_NE(raised_by(fan).find("fan_pwm 230 at or above fan_max_pwm 200"), std::string::npos)
        << raised_by(fan);
}

TEST(MotorHealthMessages, AGoodLineRaisesNothing) {
    EXPECT_EQ(raised_by(good()), "");
}

}  // namespace
}  // namespace fg
