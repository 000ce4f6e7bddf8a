// Black-box (issue 10 item 5): the real `firegimbal --sim` under libfaketime
// (Debian's faketime 0.9.10), with a real mosquitto. The fake wall clock is
// read from a timestamp file on every call (FAKETIME_TIMESTAMP_FILE with
// FAKETIME_NO_CACHE=1), so a test steps it while the daemon runs;
// DONT_FAKE_MONOTONIC=1 keeps the steady clock (every timer) real.

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "tests/support/scoped_env.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

constexpr const char* kLibFaketime = "/usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1";

class ClockE2E : public TowerTest {
  protected:
    void SetUp() override {
        ASSERT_TRUE(std::filesystem::exists(kLibFaketime)) << "install the faketime package";
        TowerTest::SetUp();
        tower_.config().set("clock", "earliest", "2020-01-01");
        set_fake_time("+0");
    }
    // "+0" real time, "-2h" two hours back, "@1970-01-02 00:00:00" a fixed start.
    void set_fake_time(const std::string& spec) { write_file(stamp_, spec + "\n"); }
    void start_faked() {
        ScopedEnv preload("LD_PRELOAD", std::string(kLibFaketime));
        ScopedEnv file("FAKETIME_TIMESTAMP_FILE", stamp_.string());
        ScopedEnv no_cache("FAKETIME_NO_CACHE", std::string("1"));
        ScopedEnv monotonic("DONT_FAKE_MONOTONIC", std::string("1"));
        // Under `make sanitize` libasan must come first; a preloaded libfaketime is
        // fine for it, so let ASan skip that check (a no-op in other builds).
        const char* asan = std::getenv("ASAN_OPTIONS");
        ScopedEnv asan_options("ASAN_OPTIONS", std::string(asan ? asan : "") +
                                                   (asan && *asan ? ":" : "") +
                                                   "verify_asan_link_order=0");
        tower_.start();
    }
    // The names of `camera`'s CamEvents since the probe was cleared, once it has `count`
    // (the probe shows each message to the predicate once, in order).
    std::vector<std::int64_t> names_of(const std::string& camera, std::size_t count) {
        std::vector<std::int64_t> out;
        wait_event(
            probe_,
            [&](const Json& e) {
                if (e.at("camera") == camera) out.push_back(e.at("timestamp").get<std::int64_t>());
                return out.size() >= count;
            },
            30s);
        return out;
    }

    std::filesystem::path stamp_ = dir_.path() / "faketime.stamp";
};

void expect_strictly_increasing(const std::vector<std::int64_t>& v) {
    for (std::size_t i = 1; i < v.size(); ++i)
        EXPECT_LT(v[i - 1], v[i]) << "name " << i << " of " << v.size();
}

TEST_F(ClockE2E, At1970TheDaemonHoldsCaptureSaysWhyAndCapturesOnceTheClockIsSet) {
    tower_.config().set("clock", "earliest", "2026-01-01");
    set_fake_time("@1970-01-02 00:00:00");
    start_faked();
    auto held = wait_status(
        probe_,
        [](const Json& s) {
            return s.at("uptime_s").get<double>() >= 3.0 &&
                   s.at("counters").at("telemetry_lines").get<std::uint64_t>() > 10;
        },
        30s);
    ASSERT_TRUE(held) << tower_.log();
    EXPECT_EQ(held->at("clock").at("trusted"), false) << held->dump();
    const std::string reason = held->at("clock").at("reason").get<std::string>();
    EXPECT_NE(reason.find("1970-01-0"), std::string::npos) << reason;
    EXPECT_NE(reason.find("earliest 2026-01-01"), std::string::npos) << reason;
    EXPECT_EQ(held->at("capture_held"), "clock: " + reason) << held->dump();
    EXPECT_EQ(held->at("counters").at("frames_saved"), 0) << held->dump();
    EXPECT_TRUE(events(probe_).empty());

    set_fake_time("+0");  // NTP synced: the clock steps to the real time
    auto ev = wait_event(
        probe_, [](const Json&) { return true; }, 30s);
    ASSERT_TRUE(ev) << "no capture after the clock was set\n" << tower_.log();
    EXPECT_GT(ev->at("timestamp").get<std::int64_t>(), 1'767'225'600'000LL);  // 2026-01-01
    EXPECT_FALSE(ev->contains("clock_trusted")) << ev->dump();
    auto trusted =
        wait_status(probe_, [](const Json& s) { return s.at("clock").at("trusted") == true; });
    ASSERT_TRUE(trusted);
    EXPECT_TRUE(trusted->at("clock").at("reason").is_null());
    tower_.stop();
}

TEST_F(ClockE2E, UnderFlagTheDaemonCapturesAt1970AndMarksEveryCamEvent) {
    tower_.config().set("clock", "unsynced", "flag");
    set_fake_time("@1970-01-02 00:00:00");
    start_faked();
    auto ev = wait_event(
        probe_, [](const Json&) { return true; }, 30s);
    ASSERT_TRUE(ev) << tower_.log();
    EXPECT_EQ(ev->at("clock_trusted"), false) << ev->dump();
    EXPECT_LT(ev->at("timestamp").get<std::int64_t>(), 2LL * 86'400'000) << ev->dump();
    auto s =
        wait_status(probe_, [](const Json& j) { return j.at("clock").at("trusted") == false; });
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->at("capture_held").is_null()) << s->dump();
    tower_.stop();
}

TEST_F(ClockE2E, NamesStayStrictlyIncreasingWhenTheClockStepsBackAndAcrossARestart) {
    start_faked();
    const auto before = names_of("RGB", 3);
    ASSERT_GE(before.size(), 3u) << tower_.log();

    set_fake_time("-2h");
    const auto after = names_of("RGB", before.size() + 5);
    ASSERT_GE(after.size(), before.size() + 5) << tower_.log();
    expect_strictly_increasing(after);
    // Two hours behind the last name the clock cannot name files: each is the last
    // one + 1 ms (the first one or two may have been triggered before the step).
    const std::size_t last = after.size() - 1;
    EXPECT_EQ(after[last], after[last - 1] + 1);
    EXPECT_EQ(after[last - 1], after[last - 2] + 1);
    tower_.stop();

    probe_.clear();
    start_faked();  // still two hours behind
    const auto restarted = names_of("RGB", 2);
    ASSERT_GE(restarted.size(), 2u) << tower_.log();
    EXPECT_EQ(restarted.front(), after.back() + 1) << "a name of the last run was reused";
    expect_strictly_increasing(restarted);
    tower_.stop();

    // On disk: every name of every camera once, none overwritten.
    std::map<std::string, std::size_t> files;
    for (const auto& f : std::filesystem::recursive_directory_iterator(tower_.storage()))
        if (f.path().extension() == ".jxl") ++files[f.path().parent_path().filename().string()];
    EXPECT_GE(files["RGB"], after.size() + restarted.size());
}

}  // namespace
}  // namespace fg::test
