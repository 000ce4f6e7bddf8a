// fg-soak's pure parts (tools/soak): the fault schedule from a seed, the reconciliation
// of CamEvents with files, the flatness fit, recovery times, the report, the options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "tools/soak/descriptor_census.hpp"
#include "tools/soak/fault_schedule.hpp"
#include "tools/soak/flat_fit.hpp"
#include "tools/soak/reconcile.hpp"
#include "tools/soak/recovery.hpp"
#include "tools/soak/soak_options.hpp"
#include "tools/soak/soak_report.hpp"

namespace fg::soak {
namespace {

using nlohmann::json;

bool same(const PlannedFault& a, const PlannedFault& b) {
    return a.kind == b.kind && a.gap == b.gap && a.hold == b.hold;
}

TEST(FaultSchedule, SplitMix64MatchesItsPublishedReferenceOutput) {
    // The first outputs for seed 0 of the reference implementation (Vigna, splitmix64.c).
    SplitMix64 rng(0);
    EXPECT_EQ(rng.next(), 0xe220a8397b1dcdafULL);
    EXPECT_EQ(rng.next(), 0x6e789e6aa1b965f4ULL);
    EXPECT_EQ(rng.next(), 0x06c45d188009454fULL);
}

TEST(FaultSchedule, TheSameSeedAlwaysGivesTheSameFaultsAndAnotherSeedOthers) {
    const ScheduleSettings s;
    const auto a = plan_faults(42, s, 30), b = plan_faults(42, s, 30), c = plan_faults(43, s, 30);
    ASSERT_EQ(a.size(), 30u);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), same));
    EXPECT_FALSE(std::equal(a.begin(), a.end(), c.begin(), same));
}

TEST(FaultSchedule, EachRoundInjectsEveryEnabledKindOnce) {
    const ScheduleSettings s;
    const std::size_t kinds = s.kinds.size();
    const auto plan = plan_faults(7, s, kinds * 3);
    for (std::size_t round = 0; round < 3; ++round) {
        std::set<FaultKind> seen;
        for (std::size_t i = 0; i < kinds; ++i)
            seen.insert(plan[round * kinds + i].kind);
        EXPECT_EQ(seen.size(), kinds) << "round " << round;
    }
}

TEST(FaultSchedule, GapsAndHoldsStayWithinTheirRanges) {
    ScheduleSettings s;
    s.min_gap = Millis(3000);
    s.max_gap = Millis(4000);
    s.min_hold = Millis(1000);
    s.max_hold = Millis(1000);
    for (const auto& f : plan_faults(99, s, 200)) {
        EXPECT_GE(f.gap, s.min_gap);
        EXPECT_LE(f.gap, s.max_gap);
        EXPECT_EQ(f.hold, Millis(1000));
    }
}

TEST(FaultSchedule, OnlyTheNamedKindsAreInjected) {
    ScheduleSettings s;
    s.kinds = parse_fault_list("daemon_kill,broker_freeze");
    for (const auto& f : plan_faults(1, s, 20))
        EXPECT_TRUE(f.kind == FaultKind::DaemonKill || f.kind == FaultKind::BrokerFreeze);
}

TEST(FaultSchedule, AnUnknownFaultNameIsRefusedNamingItAndTheAllowedOnes) {
    try {
        parse_fault_list("daemon_kill,lens_fog");
        FAIL() << "accepted lens_fog";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'lens_fog'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("serial_silence"), std::string::npos) << e.what();
    }
}

TEST(FaultSchedule, EveryKindsNameReadsBackAsThatKind) {
    for (const auto kind : all_fault_kinds())
        EXPECT_EQ(fault_from_name(fault_name(kind)), kind);
}

TEST(Reconcile, EveryFileWithItsCamEventHoldsAndDuplicatesCountOnce) {
    const std::set<std::string> files{"T01/RGB/1.jxl", "T01/NIR/2.jxl"};
    const auto r = reconcile({"T01/RGB/1.jxl", "T01/NIR/2.jxl", "T01/RGB/1.jxl"}, files, 0);
    EXPECT_TRUE(r.ok) << r.verdict;
    EXPECT_EQ(r.events_received, 3u);
    EXPECT_EQ(r.events_unique, 2u);
    EXPECT_EQ(r.files, 2u);
}

TEST(Reconcile, AFileWithoutItsCamEventFailsUnlessTheDaemonCountedItsDrop) {
    const std::set<std::string> files{"T01/RGB/1.jxl", "T01/RGB/2.jxl"};
    const auto lost = reconcile({"T01/RGB/2.jxl"}, files, 0);
    EXPECT_FALSE(lost.ok);
    EXPECT_EQ(lost.files_without_event, std::vector<std::string>{"T01/RGB/1.jxl"});
    EXPECT_NE(lost.verdict.find("T01/RGB/1.jxl"), std::string::npos) << lost.verdict;
    EXPECT_TRUE(reconcile({"T01/RGB/2.jxl"}, files, 1).ok);
    EXPECT_FALSE(reconcile({"T01/RGB/1.jxl", "T01/RGB/2.jxl"}, files, 1).ok)
        << "a counted drop that did not happen is a mismatch too";
}

TEST(Reconcile, ACamEventNamingNoSavedFileFails) {
    const auto r = reconcile({"T01/RGB/1.jxl", "T01/RGB/9.jxl"}, {"T01/RGB/1.jxl"}, 0);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.events_without_file, std::vector<std::string>{"T01/RGB/9.jxl"});
}

std::vector<Sample> line(double slope, double noise, int n) {
    std::vector<Sample> s;
    for (int i = 0; i < n; ++i)
        s.push_back({static_cast<double>(i), 100.0 + slope * i + (i % 2 ? noise : -noise)});
    return s;
}

TEST(FlatFit, AnExactLineIsFittedWithNoResidual) {
    const auto f = fit_line(line(0.5, 0.0, 10));
    ASSERT_TRUE(f);
    EXPECT_NEAR(f->slope, 0.5, 1e-12);
    EXPECT_NEAR(f->intercept, 100.0, 1e-9);
    EXPECT_NEAR(f->residual_sd, 0.0, 1e-9);
    EXPECT_FALSE(fit_line({{1.0, 2.0}, {1.0, 3.0}})) << "no time spread: no line";
}

TEST(FlatFit, NoiseWithoutATrendIsFlat) {
    const FlatRule rule{0.0, 10, 0.5, 3.0};
    const auto v = judge_flat(line(0.0, 2.0, 120), rule);
    EXPECT_TRUE(v.judged);
    EXPECT_TRUE(v.flat) << "rise " << v.rise << " allowed " << v.allowed;
}

TEST(FlatFit, ASteadyLeakAboveTheNoiseAndTheFloorIsRising) {
    const FlatRule rule{0.0, 10, 4.0, 3.0};
    const auto v = judge_flat(line(0.1, 0.5, 300), rule);  // +30 over 300 s, noise 0.5
    EXPECT_TRUE(v.judged);
    EXPECT_FALSE(v.flat) << "rise " << v.rise << " allowed " << v.allowed;
}

TEST(FlatFit, TheWarmUpIsNotJudgedAndAShortLifetimeIsNotJudgedAtAll) {
    auto s = line(0.0, 0.1, 100);
    for (int i = 0; i < 30; ++i)
        s[static_cast<std::size_t>(i)].value = 10.0 + i;  // growing during the warm-up
    EXPECT_TRUE(judge_flat(s, FlatRule{30.0, 20, 1.0, 3.0}).flat);
    const auto short_life = judge_flat(line(5.0, 0.0, 40), FlatRule{30.0, 20, 1.0, 3.0});
    EXPECT_FALSE(short_life.judged);
    EXPECT_TRUE(short_life.flat);
}

// The CI soak's failing shape: 26 descriptors first and last, a few samples late in the
// window above it (what those descriptors were, the report of then did not say).
std::vector<Sample> descriptors_with_late_transients() {
    std::vector<Sample> s;
    for (int i = 0; i < 31; ++i)
        s.push_back({static_cast<double>(i), 26.0});
    for (const int i : {24, 26, 27, 29, 30})
        s[static_cast<std::size_t>(i)].value = 30.0;
    return s;
}

TEST(FlatFit, TheEnvelopesAreTheSmallestAndLargestValueOfTheWindowUpToEachSample) {
    const std::vector<Sample> s{{0, 5}, {1, 3}, {2, 9}, {3, 8}, {4, 7}, {5, 6}};
    const auto floor = envelope(s, 2.0, Envelope::Floor);
    const auto ceiling = envelope(s, 2.0, Envelope::Ceiling);
    ASSERT_EQ(floor.size(), s.size());
    ASSERT_EQ(ceiling.size(), s.size());
    const std::vector<double> lowest{5, 3, 3, 3, 7, 6};
    const std::vector<double> highest{5, 5, 9, 9, 9, 8};
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(floor[i].t_s, s[i].t_s);
        EXPECT_EQ(floor[i].value, lowest[i]) << "at " << i;
        EXPECT_EQ(ceiling[i].value, highest[i]) << "at " << i;
    }
}

TEST(FlatFit, DescriptorsOpenForAMomentAreNotALeakOnTheirEnvelopes) {
    const auto s = descriptors_with_late_transients();
    const FlatRule raw{15.0, 15, 3.0, 3.0};
    EXPECT_FALSE(judge_flat(s, raw).flat) << "the raw line reads the moments as a rise";
    auto on_envelopes = raw;
    on_envelopes.envelope_s = 5.0;
    const auto v = judge_flat(s, on_envelopes);
    EXPECT_TRUE(v.judged);
    EXPECT_TRUE(v.flat) << "rise " << v.rise << " allowed " << v.allowed;
}

// Four descriptors closed for a few seconds early in the judged window, then open again
// (a soak showed such a dip late in a lifetime with no fault injected; 4 is the GigE
// camera's count). The floor alone reads that as a rise of 4.
TEST(FlatFit, DescriptorsClosedForAMomentEarlyAreNotALeakEither) {
    std::vector<Sample> s;
    for (int i = 0; i < 31; ++i)
        s.push_back({static_cast<double>(i), i >= 15 && i <= 17 ? 24.0 : 28.0});
    const FlatRule rule{15.0, 15, 3.0, 3.0, 5.0};
    EXPECT_FALSE(judge_flat(envelope(s, 5.0, Envelope::Floor), FlatRule{15.0, 15, 3.0, 3.0}).flat)
        << "the floor alone reads the dip as a rise";
    const auto v = judge_flat(s, rule);
    EXPECT_TRUE(v.judged);
    EXPECT_TRUE(v.flat) << "rise " << v.rise << " allowed " << v.allowed;
}

TEST(FlatFit, ALeakRaisesBothEnvelopesAndIsRising) {
    auto s = descriptors_with_late_transients();
    for (auto& sample : s)
        sample.value += std::floor(sample.t_s / 3.0);  // one every 3 s
    const FlatRule on_envelopes{15.0, 15, 3.0, 3.0, 5.0};
    const auto v = judge_flat(s, on_envelopes);
    EXPECT_TRUE(v.judged);
    EXPECT_FALSE(v.flat) << "rise " << v.rise << " allowed " << v.allowed;
}

TEST(FlatFit, TheRulesTextNamesEachRulesOwnNumbers) {
    const auto t = flat_rule_texts(FlatRule{20.0, 12, 6.0, 2.5}, FlatRule{20.0, 12, 5.0, 4.0, 7.0});
    EXPECT_NE(t.rss.find("after its first 20 s (at least 12 samples)"), std::string::npos) << t.rss;
    EXPECT_NE(t.rss.find("max(6 MiB, 2.5 x"), std::string::npos) << t.rss;
    EXPECT_NE(t.fd.find("count of the 7 s up to it"), std::string::npos) << t.fd;
    EXPECT_NE(t.fd.find("max(5, 4 x"), std::string::npos) << t.fd;
}

TEST(FlatFit, RulesTheTextCannotStateOnceAreRefused) {
    EXPECT_THROW(flat_rule_texts(FlatRule{20.0, 12}, FlatRule{15.0, 12}), std::invalid_argument);
    EXPECT_THROW(flat_rule_texts(FlatRule{20.0, 12}, FlatRule{20.0, 15}), std::invalid_argument);
}

TEST(DescriptorCensus, ALinkTargetIsItsKindWithoutTheInode) {
    EXPECT_EQ(descriptor_kind("socket:[2407110]"), "socket");
    EXPECT_EQ(descriptor_kind("pipe:[9]"), "pipe");
    EXPECT_EQ(descriptor_kind("anon_inode:[eventfd]"), "anon_inode:[eventfd]");
    EXPECT_EQ(descriptor_kind("/disk/images/.firegimbal.lock"), "/disk/images/.firegimbal.lock");
}

TEST(DescriptorCensus, TheDescriptorsBeyondTheBaseAreCountedByKind) {
    const std::vector<std::string> base{"socket", "/dev/null", "pipe"};
    EXPECT_EQ(descriptors_beyond(
                  base, {"pipe", "socket", "socket", "/dev/null", "socket", "/disk/a.jxl.tmp"}),
              "/disk/a.jxl.tmp, socket x2");
    EXPECT_EQ(descriptors_beyond(base, base), "");
    EXPECT_EQ(descriptors_beyond(base, {"socket"}), "") << "fewer is nothing beyond";
}

json healthy_status() {
    return json::parse(R"({"serial_open":true,"cameras_online":{"RGB":true,"NIR":true},
        "health":{"faults":[]},"capture_held":null})");
}

TEST(Recovery, AStatusIsHealthyOnlyWithThePortOpenEveryCameraNoFaultAndNoHold) {
    EXPECT_TRUE(status_is_healthy(healthy_status()));
    auto s = healthy_status();
    s["serial_open"] = false;
    EXPECT_FALSE(status_is_healthy(s));
    s = healthy_status();
    s["cameras_online"]["NIR"] = false;
    EXPECT_FALSE(status_is_healthy(s));
    s = healthy_status();
    s["health"]["faults"] = json::array({"telemetry_stale"});
    EXPECT_FALSE(status_is_healthy(s));
    s = healthy_status();
    s["capture_held"] = "disk full";
    EXPECT_FALSE(status_is_healthy(s));
}

TEST(Recovery, ItIsTheLaterOfTheFirstNewFrameAndTheFirstHealthyStatus) {
    FaultRecord broker;
    broker.kind = FaultKind::BrokerKill;
    broker.injected_s = 10.0;
    RecoveryWatch w(broker, 12.0, 1'000'000);
    w.on_event(12.5, 999'000);  // an old CamEvent resent: not a new frame
    EXPECT_FALSE(w.done());
    w.on_status(13.0, false);
    w.on_status(14.0, true);
    EXPECT_FALSE(w.done());
    w.on_event(15.5, 1'002'000);
    ASSERT_TRUE(w.done());
    const auto& r = w.record();
    EXPECT_DOUBLE_EQ(*r.to_event_s, 0.5);
    EXPECT_DOUBLE_EQ(*r.to_healthy_s, 2.0);
    EXPECT_DOUBLE_EQ(*r.to_frame_s, 3.5);
    EXPECT_DOUBLE_EQ(*r.recovery_s(), 3.5);
}

TEST(Recovery, WithoutAHealthyStatusThereIsNoRecoveryTime) {
    FaultRecord disk;
    disk.kind = FaultKind::DiskFull;
    disk.injected_s = 1.0;
    RecoveryWatch w(disk, 2.0, 0);
    w.on_event(3.0, 5);
    EXPECT_FALSE(w.record().recovered());
    EXPECT_FALSE(w.record().recovery_s());
}

SoakReport sample_report() {
    SoakReport r;
    r.seed = 1234;
    r.planned_s = 300;
    r.actual_s = 301.5;
    r.cameras = {"RGB", "NIR"};
    r.reconciliation = reconcile({"T01/RGB/1.jxl"}, {"T01/RGB/1.jxl"}, 0);
    FaultRecord f{FaultKind::DaemonKill, 10.0, 11.0, 2.0, 2.5, 3.0, {}};
    r.faults = {f};
    Lifetime l;
    l.cycles = 40;
    l.end = "daemon_kill (exit 137)";
    r.lifetimes = {l, l};
    r.loop_lag_max_ms = 12.3;
    return r;
}

TEST(SoakReportFormat, TheMarkdownNamesSeedCountsEachFaultAndItsRecovery) {
    const std::string md = to_markdown(sample_report());
    EXPECT_NE(md.find("PASSED"), std::string::npos);
    EXPECT_NE(md.find("| seed | 1234 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| cycles | 80 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| daemon_kill | 1 | 1 | 3.0 s |"), std::string::npos) << md;
    EXPECT_NE(md.find("12.3 ms"), std::string::npos) << md;
}

TEST(SoakReportFormat, AFailedSoakSaysSoAndListsWhy) {
    auto r = sample_report();
    r.failures = {"reconciliation: 1 file(s) without a CamEvent"};
    const std::string md = to_markdown(r);
    EXPECT_NE(md.find("FAILED"), std::string::npos);
    EXPECT_NE(md.find("- reconciliation: 1 file(s) without a CamEvent"), std::string::npos);
    const auto j = to_json(r);
    EXPECT_EQ(j["passed"], false);
    EXPECT_EQ(j["failures"].size(), 1u);
}

TEST(SoakReportFormat, TheJsonCarriesTheSameNumbers) {
    const auto j = to_json(sample_report());
    EXPECT_EQ(j["seed"], 1234);
    EXPECT_EQ(j["cycles"], 80);
    EXPECT_EQ(j["frames_saved"], 1);
    EXPECT_EQ(j["events_unique"], 1);
    EXPECT_EQ(j["faults"][0]["kind"], "daemon_kill");
    EXPECT_DOUBLE_EQ(j["faults"][0]["recovery_s"].get<double>(), 3.0);
    EXPECT_DOUBLE_EQ(j["loop_lag_max_ms"].get<double>(), 12.3);
    EXPECT_EQ(j["lifetimes"].size(), 2u);
}

TEST(SoakOptionsParse, DurationsTakeSecondsMinutesOrHours) {
    EXPECT_EQ(parse_duration("90s").count(), 90);
    EXPECT_EQ(parse_duration("5m").count(), 300);
    EXPECT_EQ(parse_duration("2h").count(), 7200);
    EXPECT_EQ(parse_duration("45").count(), 45);
    for (const char* bad : {"", "0", "5x", "-3m", "1.5h", "200h"})
        EXPECT_THROW(parse_duration(bad), std::invalid_argument) << bad;
}

TEST(SoakOptionsParse, ABadFlagOrValueIsNamedInTheError) {
    try {
        parse_soak_args({"--gap", "9-3"});
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("--gap = '9-3'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(parse_soak_args({"--frobnicate", "1"}), std::invalid_argument);
    EXPECT_THROW(parse_soak_args({"--seed"}), std::invalid_argument);
    const auto o = parse_soak_args({"--seed", "7", "--hold", "2-3", "--cameras", "4"});
    EXPECT_EQ(o.seed, 7u);
    EXPECT_EQ(o.schedule.min_hold, Millis(2000));
    EXPECT_EQ(o.schedule.max_hold, Millis(3000));
    EXPECT_EQ(o.cameras, 4);
}

}  // namespace
}  // namespace fg::soak
