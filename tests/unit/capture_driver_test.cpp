// CaptureDriver on a manually run io_context: it carries out the pure cycle's
// actions through its hooks, arms one timer for the next deadline, and holds
// capture while homing runs or the motor's position cannot be trusted. The
// cycle's own timing rules are in capture_cycle_test (fake time); here the
// timer is real and the test waits for it with io.run_one_for().

#include "app/capture_driver.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "tests/support/cycle_fixtures.hpp"

namespace fg {
namespace {

using namespace std::chrono_literals;

CycleSettings one_cycle_settings() {
    CycleSettings s = test::one_trigger_cycles();
    s.interval = Millis{3600000};  // one cycle at start, then only what the test asks for
    s.trigger_spacing = Millis{10};
    return s;
}

using test::stationary_at;

class CaptureDriverTest : public ::testing::Test {
  protected:
    CaptureDriver::Hooks hooks() {
        CaptureDriver::Hooks h;
        h.send_line = [this](const std::string& line) -> std::optional<std::string> {
            sent_.push_back(line);
            if (port_closed_) return "serial /dev/ttyACM0 closed";
            return std::nullopt;
        };
        h.trigger_all = [this](const TriggerTag& tag) {
            triggers_.push_back(tag);
            return std::vector<std::string>{};  // no camera: a kept trigger ends the cycle
        };
        h.on_finished = [this](std::uint64_t cycle) { finished_.push_back(cycle); };
        h.on_aborted = [this](std::uint64_t, const std::string& reason) {
            aborted_.push_back(reason);
        };
        h.on_health = [this](const HealthEvent& e) { health_.push_back(e.message); };
        h.rehome = [this] { ++rehomes_; };
        return h;
    }
    /// Runs handlers (waiting for the armed timer) until `done` or 5 s of idle timer waits.
    bool run_until(const std::function<bool()>& done) {
        for (int i = 0; i < 100 && !done(); ++i) {
            io_.restart();  // an io_context that ran out of work stays stopped until then
            if (io_.run_one_for(5s) == 0) return done();
        }
        return done();
    }

    boost::asio::io_context io_;
    CaptureDriver driver_{io_, one_cycle_settings(), HealthSettings{}, hooks()};
    std::vector<std::string> sent_;
    std::vector<TriggerTag> triggers_;
    std::vector<std::uint64_t> finished_;
    std::vector<std::string> aborted_;
    std::vector<std::string> health_;
    int rehomes_ = 0;
    bool port_closed_ = false;
};

TEST_F(CaptureDriverTest, ACycleStopsTheGimbalWaitsForStationaryTriggersAndFinishes) {
    driver_.start(ControlMode::Point, 45.0);
    ASSERT_EQ(sent_, std::vector<std::string>{"kd45"});
    EXPECT_TRUE(triggers_.empty());
    driver_.on_telemetry(stationary_at(45.0));
    // Never sooner than stop_delay after the stop request: the timer brings it.
    EXPECT_TRUE(triggers_.empty());
    ASSERT_TRUE(run_until([&] { return !finished_.empty(); })) << "the cycle did not finish";
    ASSERT_EQ(triggers_.size(), 1u);
    EXPECT_TRUE(triggers_[0].keep);
    EXPECT_EQ(triggers_[0].cycle, 1u);
    EXPECT_GT(triggers_[0].unix_ms, 1700000000000) << "stamped with the wall clock";
    EXPECT_EQ(finished_, std::vector<std::uint64_t>{1});
    EXPECT_TRUE(aborted_.empty());
}

// Issue 9 item 5: a move the serial port refused used to leave the cycle waiting for a
// stop that was never asked for.
TEST_F(CaptureDriverTest, AMoveTheSerialPortRefusesAbortsTheCycle) {
    port_closed_ = true;
    driver_.start(ControlMode::Point, 45.0);
    ASSERT_EQ(sent_, std::vector<std::string>{"kd45"});
    ASSERT_EQ(aborted_.size(), 1u);
    EXPECT_EQ(aborted_[0], "motor command not sent: serial /dev/ttyACM0 closed");
    EXPECT_EQ(driver_.cycle().phase(), CaptureCycle::Phase::Waiting);
    EXPECT_TRUE(triggers_.empty());
}

TEST_F(CaptureDriverTest, TheCaptureCommandRunsAnotherCycleInPause) {
    driver_.start(ControlMode::Pause, std::nullopt);
    EXPECT_TRUE(sent_.empty()) << "paused: no cycle, no motor command";
    driver_.capture_now();
    driver_.on_telemetry(stationary_at(10.0));
    ASSERT_TRUE(run_until([&] { return !finished_.empty(); }));
    EXPECT_TRUE(sent_.empty()) << "in pause the cycle waits where the gimbal stands";
    ASSERT_EQ(triggers_.size(), 1u);
}

TEST_F(CaptureDriverTest, HomingHoldsCaptureUntilReleased) {
    driver_.set_homing_hold(true);  // before start, as --init does
    driver_.start(ControlMode::Point, 90.0);
    EXPECT_EQ(driver_.hold_reason(), "homing");
    EXPECT_TRUE(driver_.cycle().held());
    EXPECT_TRUE(sent_.empty());
    driver_.set_homing_hold(false);
    EXPECT_EQ(driver_.hold_reason(), "");
    EXPECT_EQ(sent_, std::vector<std::string>{"kd90"}) << "released: the cycle starts at once";
}

TEST_F(CaptureDriverTest, AStallHoldsCaptureAndRecoveryRehomesWhenAsked) {
    driver_.set_rehome_on_recovery(true);
    driver_.start(ControlMode::Point, 45.0);
    MotorTelemetry stall = stationary_at(45.0);
    stall.sgt_stat = 1;
    driver_.on_telemetry(stall);
    EXPECT_EQ(driver_.hold_reason(), "fault: stall");
    EXPECT_TRUE(driver_.cycle().held());
    ASSERT_FALSE(health_.empty());
    EXPECT_EQ(aborted_.size(), 1u) << "the running cycle is aborted by the hold";
    for (int i = 0; i < HealthSettings{}.clear_samples; ++i)
        driver_.on_telemetry(stationary_at(45.0));
    EXPECT_EQ(driver_.hold_reason(), "");
    EXPECT_EQ(rehomes_, 1);
}

TEST_F(CaptureDriverTest, AfterStopNothingIsTriggeredOrSent) {
    driver_.start(ControlMode::Point, 45.0);
    driver_.stop();
    driver_.on_telemetry(stationary_at(45.0));
    driver_.set_mode(ControlMode::Point, 100.0);
    driver_.capture_now();
    io_.poll();  // the cancelled timer's handler
    io_.restart();
    EXPECT_EQ(sent_, std::vector<std::string>{"kd45"});
    EXPECT_TRUE(triggers_.empty());
    EXPECT_EQ(io_.run_one_for(10ms), 0u) << "a timer is still armed";
}

}  // namespace
}  // namespace fg
