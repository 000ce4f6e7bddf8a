// What the daemon sends to systemd and when (app/service_reporter), on a
// manually run io_context with real timers of a few milliseconds; the
// notifications are recorded instead of sent. The real socket is in
// tests/e2e/systemd_notify_e2e_test.cpp.
#include "app/service_reporter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace fg {
namespace {

using namespace std::chrono_literals;

class ServiceReporterTest : public ::testing::Test {
  protected:
    ServiceReporter::Settings settings(std::vector<std::string> parts = {"serial"}) {
        ServiceReporter::Settings s;
        s.enabled = true;
        s.parts = std::move(parts);
        s.ready_patience = 10s;
        s.status_interval = 20ms;
        s.watchdog_interval = 20ms;  // a ping every 10 ms
        s.encoder_stall = 60ms;
        return s;
    }

    ServiceReporter make(ServiceReporter::Settings s) {
        return ServiceReporter(
            io_, std::move(s),
            ServiceReporter::Hooks{[this](const std::string& a) -> std::optional<std::string> {
                                       sent_.push_back(a);
                                       return std::nullopt;
                                   },
                                   [this] { return status_; }, [this] { return waiting_; }});
    }

    std::size_t count(const std::string& prefix, std::size_t from = 0) const {
        return static_cast<std::size_t>(
            std::count_if(sent_.begin() + static_cast<long>(from), sent_.end(),
                          [&](const std::string& m) { return m.rfind(prefix, 0) == 0; }));
    }

    // Runs handlers until `done` holds (false after 5 s without a handler or 10 s total).
    bool run_until(const std::function<bool()>& done) {
        const auto give_up = std::chrono::steady_clock::now() + 10s;
        while (!done()) {
            if (io_.run_one_for(5s) == 0 || std::chrono::steady_clock::now() > give_up)
                return done();
        }
        return true;
    }

    boost::asio::io_context io_;
    std::vector<std::string> sent_;
    StatusReport status_ = [] {
        StatusReport s;
        s.mode = "sweep";
        return s;
    }();
    std::size_t waiting_ = 0;
};

TEST_F(ServiceReporterTest, ReadyWaitsForEveryPartAndCarriesTheFirstStatusLine) {
    auto r = make(settings({"serial", "camera RGB"}));
    r.part_answered("serial");  // before start: kept, not yet sent
    r.start();
    EXPECT_EQ(count("READY=1"), 0u);
    r.part_answered("camera RGB");
    ASSERT_EQ(count("READY=1"), 1u);
    const auto ready = std::find_if(sent_.begin(), sent_.end(), [](const std::string& m) {
        return m.rfind("READY=1", 0) == 0;
    });
    EXPECT_EQ(ready->rfind("READY=1\nSTATUS=sweep, heading unknown", 0), 0u) << *ready;
    r.part_answered("camera RGB");
    EXPECT_EQ(count("READY=1"), 1u) << "READY=1 is sent once";
}

TEST_F(ServiceReporterTest, APartThatNeverAnswersDelaysReadyOnlyUntilPatienceRunsOut) {
    auto s = settings({"serial", "camera RGB"});
    s.ready_patience = 30ms;
    s.watchdog_interval.reset();
    auto r = make(std::move(s));
    r.start();
    r.part_answered("serial");
    EXPECT_EQ(count("READY=1"), 0u);
    ASSERT_TRUE(run_until([&] { return count("READY=1") == 1; }));
}

TEST_F(ServiceReporterTest, PingsTheWatchdogFromTheLoopWhileItIsHealthy) {
    auto r = make(settings());
    r.start();
    EXPECT_EQ(count("WATCHDOG=1"), 1u) << "the first ping goes at start";
    ASSERT_TRUE(run_until([&] { return count("WATCHDOG=1") >= 5 && count("STATUS=") >= 3; }));
}

TEST_F(ServiceReporterTest, AWedgedEncoderStopsThePingsWhileStatusLinesGoOnAndSayWhy) {
    auto r = make(settings());
    r.start();
    waiting_ = 7;  // frames wait, none finishes
    ASSERT_TRUE(run_until([&] {
        return !sent_.empty() && sent_.back().find("watchdog pings withheld") != std::string::npos;
    }));
    const std::size_t withheld_at = sent_.size();
    ASSERT_TRUE(run_until([&] { return count("STATUS=", withheld_at) >= 3; }));
    EXPECT_EQ(count("WATCHDOG=1", withheld_at), 0u);
    EXPECT_NE(sent_.back().find("encoder: no frame saved or failed"), std::string::npos)
        << sent_.back();

    r.encoder_progress();  // a frame finishes: healthy again
    ASSERT_TRUE(run_until([&] { return count("WATCHDOG=1", withheld_at) >= 1; }));
}

TEST_F(ServiceReporterTest, AReloadedStatusIntervalIsFollowedAtOnce) {
    auto s = settings({});
    s.status_interval = 1h;
    s.watchdog_interval.reset();
    auto r = make(s);
    r.start();
    ASSERT_EQ(count("READY=1"), 1u);
    const std::size_t before = sent_.size();
    r.set_status_interval(10ms);
    EXPECT_TRUE(run_until([&] { return count("STATUS=", before) >= 3; }))
        << "the STATUS= lines kept the old hour";
}

TEST_F(ServiceReporterTest, StoppingSendsStoppingAndThenNothingMore) {
    auto r = make(settings());
    r.start();
    r.part_answered("serial");
    r.stopping();
    EXPECT_EQ(sent_.back().rfind("STOPPING=1\nSTATUS=stopping", 0), 0u) << sent_.back();
    const std::size_t after = sent_.size();
    io_.run_for(50ms);  // every timer was cancelled: nothing may fire in this window
    EXPECT_EQ(sent_.size(), after);
    r.part_answered("serial");
    EXPECT_EQ(sent_.size(), after);
}

TEST_F(ServiceReporterTest, DisabledWithoutANotifySocketItSendsNothingAndArmsNoTimer) {
    auto s = settings();
    s.enabled = false;
    auto r = make(std::move(s));
    r.start();
    r.part_answered("serial");
    r.encoder_progress();
    r.stopping();
    EXPECT_EQ(io_.run_one_for(50ms), 0u) << "a timer is armed";
    EXPECT_TRUE(sent_.empty());
}

}  // namespace
}  // namespace fg
