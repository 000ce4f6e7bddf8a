// The simulated pan axis with fake time: steps, short-way drives, profile timing,
// settling, is_moving polarity, homing and unknown commands.

#include "sim/motor_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/heading.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;

const TimePoint t0{};

Config::Sim physics() {
    Config::Sim s;  // defaults: 60 deg/s, 120 deg/s^2, settle 200 ms, step 30
    return s;
}

/// Advances in 10 ms ticks until the motor stops driving; returns when it stopped.
TimePoint run_until_stopped(MotorModel& m, TimePoint from, Millis limit = 60s) {
    TimePoint t = from;
    while (m.stepping() && t - from < limit) {
        t += 10ms;
        m.advance(t);
    }
    return t;
}

TEST(MotorModel, PStepsFromTheCurrentStopPosition) {
    MotorModel m(physics(), 1, 0.0, t0);
    m.command("p", t0);
    EXPECT_TRUE(m.stepping());
    EXPECT_DOUBLE_EQ(m.target(), 30.0);
    TimePoint t = run_until_stopped(m, t0) + 1s;
    m.advance(t);
    EXPECT_DOUBLE_EQ(m.heading(t), 30.0);
    m.command("p", t);
    t = run_until_stopped(m, t) + 1s;
    m.advance(t);
    EXPECT_DOUBLE_EQ(m.heading(t), 60.0);
}

TEST(MotorModel, PWrapsPast360AndReportsInRange) {
    MotorModel m(physics(), 1, 340.0, t0);
    m.command("p", t0);
    EXPECT_DOUBLE_EQ(m.target(), 10.0);
    TimePoint t = run_until_stopped(m, t0) + 1s;
    m.advance(t);
    EXPECT_DOUBLE_EQ(m.heading(t), 10.0);
    EXPECT_EQ(m.telemetry(t).Xenc, 1000);
}

TEST(MotorModel, PWhileDrivingAdvancesFromTheTarget) {
    MotorModel m(physics(), 1, 0.0, t0);
    m.command("p", t0);
    m.command("p", t0 + 100ms);
    EXPECT_DOUBLE_EQ(m.target(), 60.0);
}

TEST(MotorModel, KdTakesTheShortWayThroughZero) {
    MotorModel m(physics(), 1, 350.0, t0);
    m.command("kd10", t0);
    bool crossed_zero = false;
    TimePoint t = t0;
    while (m.stepping()) {
        t += 5ms;
        m.advance(t);
        const double h = m.heading(t);
        ASSERT_GE(h, 0.0);
        ASSERT_LT(h, 360.0);
        // The short way stays within [350, 360) U [0, 10] (plus the settling swing);
        // the long way would pass 180.
        ASSERT_TRUE(h >= 349.99 || h <= 10.0 + MotorModel::kSettleAmplitudeDeg)
            << "heading " << h << " is on the long way";
        if (h < 5.0) crossed_zero = true;
        ASSERT_LT(t - t0, 10s);
    }
    EXPECT_TRUE(crossed_zero);
    t += 1s;
    m.advance(t);
    EXPECT_DOUBLE_EQ(m.heading(t), 10.0);
}

TEST(MotorModel, KdTheShortWayBackwards) {
    MotorModel m(physics(), 1, 10.0, t0);
    m.command("kd350", t0);
    m.advance(t0 + 300ms);
    const double h = m.heading(t0 + 300ms);
    EXPECT_GT(h, 0.0);
    EXPECT_LT(h, 10.0);  // moving down from 10 towards 0
}

TEST(MotorModel, TrapezoidTimingMatchesSlewAndAccel) {
    // 90 deg at 60 deg/s, 120 deg/s^2: 0.5 s up (15 deg), 1 s cruise (60 deg), 0.5 s down.
    MotorModel m(physics(), 1, 0.0, t0);
    m.command("kd90", t0);
    m.advance(t0 + 250ms);
    EXPECT_NEAR(m.heading(t0 + 250ms), 0.5 * 120.0 * 0.25 * 0.25, 0.05);  // 3.75
    m.advance(t0 + 500ms);
    EXPECT_NEAR(m.heading(t0 + 500ms), 15.0, 0.1);
    m.advance(t0 + 1000ms);
    EXPECT_NEAR(m.heading(t0 + 1000ms), 45.0, 0.1);
    m.advance(t0 + 1950ms);
    EXPECT_TRUE(m.stepping());
    const TimePoint stop = run_until_stopped(m, t0 + 1950ms);
    EXPECT_LE(stop - t0, 2030ms);
}

TEST(MotorModel, ShortMoveIsATriangle) {
    // 10 deg never reaches 60 deg/s: 2 * sqrt(5 / 60) = 0.577 s.
    MotorModel m(physics(), 1, 0.0, t0);
    m.command("kd10", t0);
    m.advance(t0 + 550ms);
    EXPECT_TRUE(m.stepping());
    m.advance(t0 + 620ms);
    EXPECT_FALSE(m.stepping());
}

TEST(MotorModel, SettlesAroundTheTargetThenRestsExactly) {
    MotorModel m(physics(), 1, 0.0, t0);
    m.command("kd90", t0);
    const TimePoint stop = run_until_stopped(m, t0);
    double max_dev = 0.0;
    for (TimePoint t = stop; t < stop + 180ms; t += 2ms) {
        m.advance(t);
        const double dev = std::abs(m.heading(t) - 90.0);
        EXPECT_LE(dev, MotorModel::kSettleAmplitudeDeg + 1e-9);
        max_dev = std::max(max_dev, dev);
        EXPECT_EQ(m.telemetry(t).is_moving, 1) << "settling is not stepping";
    }
    EXPECT_GT(max_dev, 0.1);  // it really rings
    const TimePoint rest = stop + 250ms;
    m.advance(rest);
    EXPECT_DOUBLE_EQ(m.heading(rest), 90.0);
    EXPECT_DOUBLE_EQ(m.telemetry(rest).hdg, 90.0);
    EXPECT_EQ(m.telemetry(rest).Xenc, 9000);
    EXPECT_EQ(m.telemetry(rest).Xerr, 0);
}

TEST(MotorModel, ZeroSettleRestsAtOnce) {
    Config::Sim s = physics();
    s.settle_ms = 0;
    MotorModel m(s, 1, 0.0, t0);
    m.command("kd20", t0);
    const TimePoint stop = run_until_stopped(m, t0);
    EXPECT_DOUBLE_EQ(m.heading(stop), 20.0);
}

TEST(MotorModel, IsMovingPolarityStationaryOne) {
    MotorModel m(physics(), 1, 0.0, t0);
    EXPECT_EQ(m.telemetry(t0).is_moving, 1);
    m.command("kd45", t0);
    m.advance(t0 + 100ms);
    EXPECT_EQ(m.telemetry(t0 + 100ms).is_moving, 0);
}

TEST(MotorModel, IsMovingPolarityStationaryZero) {
    MotorModel m(physics(), 0, 0.0, t0);
    EXPECT_EQ(m.telemetry(t0).is_moving, 0);
    m.command("kd45", t0);
    m.advance(t0 + 100ms);
    EXPECT_EQ(m.telemetry(t0 + 100ms).is_moving, 1);
    const TimePoint stop = run_until_stopped(m, t0 + 100ms);
    EXPECT_EQ(m.telemetry(stop).is_moving, 0);
}

TEST(MotorModel, HomingStepsAreRecordedWithoutMotion) {
    MotorModel m(physics(), 1, 42.0, t0);
    for (const char* line : {"r", "e", "q", "y", "ud56\r"})
        m.command(line, t0 + 1s);
    EXPECT_EQ(m.homing_steps(), (std::vector<std::string>{"r", "e", "q", "y", "ud56"}));
    EXPECT_EQ(m.unknown_commands(), 0u);
    EXPECT_FALSE(m.stepping());
    EXPECT_DOUBLE_EQ(m.heading(t0 + 1s), 42.0);
}

TEST(MotorModel, UnknownCommandsAreIgnoredAndCounted) {
    MotorModel m(physics(), 1, 42.0, t0);
    for (const char* line : {"zz", "kd", "kdabc", "kd12x", "kdnan", "P", "ud55"})
        m.command(line, t0);
    m.command("", t0);  // empty lines are not commands
    EXPECT_EQ(m.unknown_commands(), 7u);
    EXPECT_EQ(m.commands().size(), 7u);
    EXPECT_EQ(m.commands().front(), "zz");
    EXPECT_FALSE(m.stepping());
    EXPECT_DOUBLE_EQ(m.heading(t0), 42.0);
}

TEST(MotorModel, KdValuesAreTakenModulo360) {
    MotorModel m(physics(), 1, 0.0, t0);
    m.command("kd370", t0);
    EXPECT_DOUBLE_EQ(m.target(), 10.0);
    m.command("kd-10", t0);
    EXPECT_DOUBLE_EQ(m.target(), 350.0);
}

TEST(MotorModel, RetargetMidMoveEndsOnTheNewTarget) {
    MotorModel m(physics(), 1, 0.0, t0);
    m.command("kd90", t0);
    m.command("kd0", t0 + 700ms);  // reverses while cruising
    TimePoint t = run_until_stopped(m, t0 + 700ms) + 1s;
    m.advance(t);
    EXPECT_DOUBLE_EQ(m.heading(t), 0.0);
}

TEST(MotorModel, EnvironmentDriftsSlowlyAndTheFanFollows) {
    MotorModel m(physics(), 1, 0.0, t0);
    const MotorTelemetry a = m.telemetry(t0);
    const MotorTelemetry b = m.telemetry(t0 + 150s);  // a quarter of the temperature period
    EXPECT_GT(b.temp, a.temp + 2.0);
    EXPECT_NE(a.humid, b.humid);
    EXPECT_GT(b.fan_pwm, a.fan_pwm);
    EXPECT_NEAR(m.telemetry(t0 + 1s).temp, a.temp, 0.1);  // slow, not noisy
    for (const auto& t : {a, b}) {
        EXPECT_GE(t.fan_pwm, 0);
        EXPECT_LE(t.fan_pwm, 255);
        EXPECT_GT(t.sgt_val, 0);
        EXPECT_GE(t.humid, 0.0);
        EXPECT_LE(t.humid, 100.0);
    }
}

TEST(MotorModel, RejectsNonPositivePhysics) {
    Config::Sim s = physics();
    s.slew_deg_s = 0.0;
    EXPECT_THROW(MotorModel(s, 1), std::invalid_argument);
}

TEST(WrapHeading, StaysInRange) {
    EXPECT_DOUBLE_EQ(normalize_heading(360.0), 0.0);
    EXPECT_DOUBLE_EQ(normalize_heading(-1e-15), 0.0);
    EXPECT_FALSE(std::signbit(normalize_heading(-0.0)));
    EXPECT_DOUBLE_EQ(normalize_heading(-90.0), 270.0);
    EXPECT_DOUBLE_EQ(normalize_heading(725.0), 5.0);
    EXPECT_DOUBLE_EQ(shortest_delta(350.0, 10.0), 20.0);
    EXPECT_DOUBLE_EQ(shortest_delta(10.0, 350.0), -20.0);
    EXPECT_DOUBLE_EQ(shortest_delta(0.0, 180.0), 180.0);
}

TEST(MotorModel, LimitedTravelGoesTheLongWayAroundTheCableStop) {
    MotorModel cont(physics(), 1, 350.0, t0);
    cont.command("kd10", t0);
    cont.advance(t0 + 100ms);
    const double h_cont = cont.heading(t0 + 100ms);
    EXPECT_TRUE(h_cont > 350.0 || h_cont < 10.0) << h_cont;  // through north

    MotorModel lim(physics(), 1, 350.0, t0);
    lim.set_travel(TravelSettings{Travel::Limited, 0.0, 0.0});
    lim.command("kd10", t0);
    TimePoint t = t0;
    while (lim.stepping() && t - t0 < 60s) {
        t += 10ms;
        lim.advance(t);
        EXPECT_FALSE(lim.heading(t) > 350.5 || (lim.heading(t) < 9.5 && lim.stepping()))
            << "crossed the stop at " << lim.heading(t);
    }
    EXPECT_DOUBLE_EQ(lim.heading(t + 1s), 10.0);
}

TEST(MotorModel, LimitedTravelPPastTheLimitReturnsToTheStart) {
    Config::Sim p = physics();
    p.step_deg = 40.0;
    MotorModel m(p, 1, 80.0, t0);
    m.set_travel(TravelSettings{Travel::Limited, 0.0, 100.0});
    m.command("p", t0);  // 120 is beyond 100: back to 0
    EXPECT_DOUBLE_EQ(m.target(), 0.0);
}

TEST(MotorModel, AStallFreezesTheAxisAndFlagsSgtStat) {
    MotorModel m(physics(), 1, 0.0, t0);
    SimFaults f;
    f.stall = true;
    m.set_faults(f, t0);
    m.command("kd90", t0);
    m.advance(t0 + 2s);
    EXPECT_DOUBLE_EQ(m.heading(t0 + 2s), 0.0);
    const MotorTelemetry stalled = m.telemetry(t0 + 2s);
    EXPECT_EQ(stalled.sgt_stat, 1);
    EXPECT_EQ(stalled.is_moving, 0);  // a move is pending
    f = SimFaults{};
    f.deviation = true;
    f.xerr_offset = 700;
    m.set_faults(f, t0 + 2s);
    const TimePoint end = run_until_stopped(m, t0 + 2s) + 1s;
    m.advance(end);
    EXPECT_DOUBLE_EQ(m.heading(end), 90.0);
    EXPECT_EQ(m.telemetry(end).deviation_warn, 1);
    EXPECT_EQ(m.telemetry(end).Xerr, 700);
    EXPECT_EQ(m.telemetry(end).sgt_stat, 0);
}

TEST(SimFaults, ControlLinesSetAndClearFaultsAndBadOnesChangeNothing) {
    SimFaults f;
    EXPECT_FALSE(apply_fault_line("stall on", f));
    EXPECT_FALSE(apply_fault_line("xerr -40\r", f));
    EXPECT_FALSE(apply_fault_line("temp 70.5", f));
    EXPECT_TRUE(f.stall);
    EXPECT_EQ(f.xerr_offset, -40);
    EXPECT_EQ(f.temp_c, 70.5);
    const SimFaults before = f;
    for (const char* bad : {"stall maybe", "xerr 1.5", "explode", "temp hot"}) {
        const auto err = apply_fault_line(bad, f);
        ASSERT_TRUE(err) << bad;
        EXPECT_NE(err->find(bad), std::string::npos) << *err;
        EXPECT_EQ(f, before);
    }
    EXPECT_FALSE(apply_fault_line("clear", f));
    EXPECT_EQ(f, SimFaults{});
}

TEST(SimFaults, GarbleSendsOneOverlongNoiseLinePerTelemetryLine) {
    SimFaults f;
    EXPECT_FALSE(apply_fault_line("garble on", f));
    EXPECT_TRUE(f.garbled);
    const std::string line = garbled_line(7);
    ASSERT_EQ(line.size(), kGarbledLineBytes + 2);
    EXPECT_GT(kGarbledLineBytes, 512u);  // the daemon's line limit
    EXPECT_EQ(line.substr(kGarbledLineBytes), "\r\n");
    EXPECT_EQ(line.find('\n'), kGarbledLineBytes + 1);  // one line, not several
    EXPECT_NE(garbled_line(8), line);
    EXPECT_FALSE(apply_fault_line("garble off", f));
    EXPECT_EQ(f, SimFaults{});
}

}  // namespace
}  // namespace fg
