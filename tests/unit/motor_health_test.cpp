// MotorHealth with fake time: each fault is raised by its cause and cleared by its
// recovery, trust follows the set of active faults, staleness is exact, and the
// environment warnings never touch trust.
#include "core/motor_health.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "tests/support/fake_time.hpp"
#include "tests/support/motor_health_fixtures.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;
using K = HealthEvent::Kind;

using test::at;

HealthSettings settings() {
    return test::health_limits();
}

MotorTelemetry good() {
    return test::healthy_line();
}

bool has(const HealthEvents& e, K kind) {
    return std::any_of(e.begin(), e.end(), [&](const HealthEvent& x) { return x.kind == kind; });
}

struct FaultCase {
    const char* name;
    Fault fault;
    void (*make_bad)(MotorTelemetry&);
};

class TelemetryFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(TelemetryFaults, RaisedOnTheFirstBadLineClearedAfterClearSamplesGoodOnes) {
    const FaultCase& fc = GetParam();
    MotorHealth h(settings(), at(0));
    EXPECT_TRUE(h.on_telemetry(good(), at(10)).empty());
    MotorTelemetry bad = good();
    fc.make_bad(bad);
    auto e = h.on_telemetry(bad, at(20));
    ASSERT_TRUE(has(e, K::FaultRaised));
    EXPECT_TRUE(has(e, K::TrustLost));
    EXPECT_NE(e[0].message.find(fc.name), std::string::npos) << e[0].message;
    EXPECT_FALSE(h.position_trusted());
    EXPECT_EQ(h.faults(), std::vector<Fault>{fc.fault});
    EXPECT_TRUE(h.on_telemetry(bad, at(30)).empty());  // no repeat while it lasts
    EXPECT_TRUE(h.on_telemetry(good(), at(40)).empty());
    EXPECT_TRUE(h.on_telemetry(good(), at(50)).empty());
    EXPECT_TRUE(h.on_telemetry(bad, at(60)).empty());  // a relapse restarts the count
    EXPECT_TRUE(h.on_telemetry(good(), at(70)).empty());
    EXPECT_TRUE(h.on_telemetry(good(), at(80)).empty());
    e = h.on_telemetry(good(), at(90));
    EXPECT_TRUE(has(e, K::FaultCleared));
    EXPECT_TRUE(has(e, K::TrustRegained));
    EXPECT_TRUE(h.position_trusted());
    EXPECT_NE(h.last_fault().find(fc.name), std::string::npos);
}

void stall(MotorTelemetry& m) {
    m.sgt_stat = 1;
}
void deviation(MotorTelemetry& m) {
    m.deviation_warn = 1;
}
void xerr(MotorTelemetry& m) {
    m.Xerr = -101;
}
std::string case_name(const ::testing::TestParamInfo<FaultCase>& p) {
    return p.param.name;
}

INSTANTIATE_TEST_SUITE_P(Each, TelemetryFaults,
                         ::testing::Values(FaultCase{"stall", Fault::Stall, stall},
                                           FaultCase{"deviation", Fault::Deviation, deviation},
                                           FaultCase{"position_error", Fault::PositionError, xerr}),
                         case_name);

TEST(MotorHealth, XerrWhileDrivingIsTrackingLagNotAFault) {
    MotorHealth h(settings(), at(0));
    MotorTelemetry t = good();
    t.is_moving = 0;  // driving
    t.Xerr = 5000;
    EXPECT_TRUE(h.on_telemetry(t, at(1)).empty());
    t.is_moving = 1;  // at rest: now it counts
    EXPECT_TRUE(has(h.on_telemetry(t, at(2)), K::TrustLost));
}

TEST(MotorHealth, XerrAtTheLimitIsFine) {
    MotorHealth h(settings(), at(0));
    MotorTelemetry t = good();
    t.Xerr = 100;
    EXPECT_TRUE(h.on_telemetry(t, at(1)).empty());
}

// Issue 9 item 12: std::llabs(INT64_MIN) is undefined and in practice stays negative,
// so the most negative Xerr passed as "within xerr_max".
TEST(MotorHealth, TheMostNegativeXerrIsAPositionErrorNotUndefinedBehaviour) {
    for (const std::int64_t x : {INT64_MIN, INT64_MIN + 1, std::int64_t{INT32_MIN}}) {
        MotorHealth h(settings(), at(0));
        MotorTelemetry t = good();
        t.Xerr = x;
        EXPECT_TRUE(has(h.on_telemetry(t, at(1)), K::TrustLost)) << x;
        EXPECT_FALSE(h.position_trusted()) << x;
    }
}

TEST(MotorHealth, TwoFaultsKeepTrustLostUntilBothClear) {
    MotorHealth h(settings(), at(0));
    MotorTelemetry t = good();
    t.sgt_stat = 1;
    t.deviation_warn = 1;
    auto e = h.on_telemetry(t, at(1));
    EXPECT_EQ(std::count_if(e.begin(), e.end(), [](auto& x) { return x.kind == K::TrustLost; }), 1);
    t.sgt_stat = 0;
    for (int i = 0; i < 3; ++i)
        e = h.on_telemetry(t, at(2 + i));
    EXPECT_TRUE(has(e, K::FaultCleared));
    EXPECT_FALSE(has(e, K::TrustRegained));
    EXPECT_EQ(h.faults(), std::vector<Fault>{Fault::Deviation});
}

TEST(MotorHealth, StopTimeoutClearsOnceTheGimbalReportsStationary) {
    MotorHealth h(settings(), at(0));
    auto e = h.on_stop_timeout("stop timeout: gimbal not stationary 30000 ms", at(10));
    ASSERT_TRUE(has(e, K::TrustLost));
    EXPECT_EQ(h.faults(), std::vector<Fault>{Fault::StopTimeout});
    MotorTelemetry moving = good();
    moving.is_moving = 0;
    for (int i = 0; i < 5; ++i)
        EXPECT_TRUE(h.on_telemetry(moving, at(20 + i)).empty());
    EXPECT_TRUE(h.on_telemetry(good(), at(30)).empty());
    EXPECT_TRUE(h.on_telemetry(good(), at(31)).empty());
    e = h.on_telemetry(good(), at(32));
    EXPECT_TRUE(has(e, K::TrustRegained));
}

TEST(MotorHealth, StalenessIsExactAndTheNextLineClearsIt) {
    MotorHealth h(settings(), at(0));
    h.on_telemetry(good(), at(500));
    EXPECT_EQ(h.next_deadline(), at(1500));
    EXPECT_TRUE(h.on_tick(at(1499)).empty());
    auto e = h.on_tick(at(1500));
    ASSERT_TRUE(has(e, K::FaultRaised));
    EXPECT_NE(e[0].message.find("telemetry_stale"), std::string::npos);
    EXPECT_NE(e[0].message.find("1000 ms"), std::string::npos);
    EXPECT_FALSE(h.next_deadline());
    EXPECT_TRUE(h.on_tick(at(5000)).empty());  // raised once
    e = h.on_telemetry(good(), at(6000));
    EXPECT_TRUE(has(e, K::TrustRegained));
    EXPECT_EQ(h.next_deadline(), at(7000));
}

TEST(MotorHealth, NoTelemetryAtAllGoesStaleFromConstruction) {
    MotorHealth h(settings(), at(100));
    EXPECT_TRUE(has(h.on_tick(at(1100)), K::TrustLost));
}

TEST(MotorHealth, WarningsComeAndGoWithoutTouchingTrust) {
    MotorHealth h(settings(), at(0));
    MotorTelemetry t = good();
    t.temp = 50.5;
    t.humid = 81.0;
    t.fan_pwm = 200;
    auto e = h.on_telemetry(t, at(1));
    EXPECT_EQ(std::count_if(e.begin(), e.end(), [](auto& x) { return x.kind == K::WarningRaised; }),
              3);
    EXPECT_TRUE(h.position_trusted());
    const std::vector<Warning> want = {Warning::TempHigh, Warning::HumidHigh, Warning::FanHigh};
    EXPECT_EQ(h.warnings(), want);
    EXPECT_NE(e[0].message.find("50.5"), std::string::npos) << e[0].message;
    e = h.on_telemetry(good(), at(2));
    EXPECT_EQ(
        std::count_if(e.begin(), e.end(), [](auto& x) { return x.kind == K::WarningCleared; }), 3);
    EXPECT_TRUE(h.warnings().empty());
}

TEST(MotorHealth, RefusesSettingsOutsideTheirRange) {
    HealthSettings s = settings();
    s.clear_samples = 0;
    EXPECT_THROW(MotorHealth(s, at(0)), std::invalid_argument);
    s = settings();
    s.stale_after = 0ms;
    EXPECT_THROW(MotorHealth(s, at(0)), std::invalid_argument);
}

}  // namespace
}  // namespace fg
