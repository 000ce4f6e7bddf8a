// Stale and repeated Commands (core/command_guard.hpp), with fake time: the
// steady clock for the one-hour window, Unix ms for `ts`.
#include "core/command_guard.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

using namespace std::chrono_literals;

constexpr UnixMs kWall = 1'766'000'000'000;  // "now" on the wall clock
const TimePoint kT0 = TimePoint{} + 1000h;

bool runs(const GuardVerdict& v) {
    return std::holds_alternative<guard::Run>(v);
}

std::optional<std::string> repeated_ack(const GuardVerdict& v) {
    if (const auto* r = std::get_if<guard::Repeat>(&v)) return r->ack;
    return std::nullopt;
}

TEST(CommandGuard, ACommandOlderThanMaxAgeIsExpired) {
    CommandGuard g({});  // 120 s
    const auto v = g.check(CommandId{"a"}, kWall - 120'001, kT0, kWall);
    ASSERT_TRUE(std::holds_alternative<guard::Expired>(v));
    EXPECT_EQ(std::get<guard::Expired>(v).age, 120'001ms);
}

TEST(CommandGuard, ACommandMaxAgeOldOrYoungerRuns) {
    CommandGuard g({});
    EXPECT_TRUE(runs(g.check(CommandId{"a"}, kWall - 120'000, kT0, kWall)));
    EXPECT_TRUE(runs(g.check(CommandId{"b"}, kWall, kT0, kWall)));
    // A station clock a little ahead of the tower's is not a stale Command.
    EXPECT_TRUE(runs(g.check(CommandId{"c"}, kWall + 5'000, kT0, kWall)));
}

TEST(CommandGuard, ACommandWithoutTsHasNoAgeCheck) {
    CommandGuard g({});
    EXPECT_TRUE(runs(g.check(CommandId{"a"}, std::nullopt, kT0, kWall)));
}

TEST(CommandGuard, MaxAgeZeroTurnsTheAgeCheckOff) {
    CommandGuard g({.max_age = 0ms});
    EXPECT_TRUE(runs(g.check(CommandId{"a"}, 0, kT0, kWall)));
}

TEST(CommandGuard, ARepeatedIdWithinAnHourGetsTheFirstAnswer) {
    CommandGuard g({});
    ASSERT_TRUE(runs(g.check(CommandId{"p1"}, kWall, kT0, kWall)));
    g.remember(CommandId{"p1"}, R"({"id":"p1","ok":true})", kT0);
    const auto again = g.check(CommandId{"p1"}, kWall, kT0 + 59min, kWall + 3'540'000);
    EXPECT_EQ(repeated_ack(again), std::optional<std::string>(R"({"id":"p1","ok":true})"));
}

TEST(CommandGuard, ARepeatedIdGetsTheFirstAnswerEvenWhenItsTsIsNowStale) {
    CommandGuard g({});
    g.remember(CommandId{std::int64_t{7}}, "first", kT0);
    const auto again = g.check(CommandId{std::int64_t{7}}, kWall - 600'000, kT0 + 10min, kWall);
    EXPECT_EQ(repeated_ack(again), std::optional<std::string>("first"));
}

TEST(CommandGuard, AnIdAnsweredMoreThanAnHourAgoRunsAgain) {
    CommandGuard g({});
    g.remember(CommandId{"p1"}, "first", kT0);
    EXPECT_TRUE(runs(g.check(CommandId{"p1"}, std::nullopt, kT0 + 1h + 1ms, kWall)));
    EXPECT_EQ(g.remembered(), 0u);
}

TEST(CommandGuard, CommandsWithoutIdAreNeverRepeats) {
    CommandGuard g({});
    g.remember(CommandId{}, "first", kT0);
    EXPECT_EQ(g.remembered(), 0u);
    EXPECT_TRUE(runs(g.check(CommandId{}, std::nullopt, kT0, kWall)));
}

TEST(CommandGuard, TheIntegerIdOneAndTheStringIdOneAreDifferentCommands) {
    CommandGuard g({});
    g.remember(CommandId{std::int64_t{1}}, "integer", kT0);
    EXPECT_TRUE(runs(g.check(CommandId{"1"}, std::nullopt, kT0, kWall)));
}

TEST(CommandGuard, TheFirstAnswerStaysWhenAnIdIsRememberedTwice) {
    CommandGuard g({});
    g.remember(CommandId{"x"}, "first", kT0);
    g.remember(CommandId{"x"}, "second", kT0 + 1s);
    EXPECT_EQ(repeated_ack(g.check(CommandId{"x"}, std::nullopt, kT0 + 2s, kWall)),
              std::optional<std::string>("first"));
}

TEST(CommandGuard, AtMostMaxRememberedAnswersAreKeptTheOldestForgottenFirst) {
    CommandGuard g({.max_remembered = 2});
    g.remember(CommandId{"a"}, "A", kT0);
    g.remember(CommandId{"b"}, "B", kT0 + 1s);
    g.remember(CommandId{"c"}, "C", kT0 + 2s);
    EXPECT_EQ(g.remembered(), 2u);
    EXPECT_TRUE(runs(g.check(CommandId{"a"}, std::nullopt, kT0 + 3s, kWall)));
    EXPECT_EQ(repeated_ack(g.check(CommandId{"c"}, std::nullopt, kT0 + 3s, kWall)),
              std::optional<std::string>("C"));
}

TEST(CommandGuard, TheMaxAgeComesFromTheConfigInSeconds) {
    Config c;
    EXPECT_EQ(command_guard_settings(c).max_age, 120'000ms);
    c.mqtt.command_max_age_s = 2.5;
    EXPECT_EQ(command_guard_settings(c).max_age, 2'500ms);
}

}  // namespace
}  // namespace fg
