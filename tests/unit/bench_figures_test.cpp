// fg-bench-table's table (tools/bench_table): verdicts against the goals, the percentiles
// and growth the figures use, and what the Markdown and JSON carry.
#include "tools/bench_table/bench_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tools/bench_table/bench_report.hpp"

namespace fg::bench {
namespace {

TEST(BenchFigures, AFigureAtItsGoalPassesAndOnTheWrongSideFails) {
    EXPECT_EQ(judged("k", "n", "≥ 0.95", 0.95, 0.95, false, "", "").verdict, Verdict::Pass);
    EXPECT_EQ(judged("k", "n", "≥ 0.95", 0.94, 0.95, false, "", "").verdict, Verdict::Fail);
    EXPECT_EQ(judged("k", "n", "≤ 5 ms", 5.0, 5.0, true, "", "").verdict, Verdict::Pass);
    EXPECT_EQ(judged("k", "n", "≤ 5 ms", 5.1, 5.0, true, "", "").verdict, Verdict::Fail);
    EXPECT_EQ(judged("k", "n", "≤ 5 ms", std::nan(""), 5.0, true, "", "").verdict, Verdict::Fail);
}

TEST(BenchFigures, ANotMeasuredFigureHasNoValueAndSaysWhy) {
    const Figure f = not_measured("idle_cpu", "idle CPU", "≤ 0.2 %", "no pty");
    EXPECT_FALSE(f.value);
    EXPECT_EQ(f.verdict, Verdict::NotMeasured);
    Table t;
    t.figures.push_back(f);
    const auto j = to_json(t);
    EXPECT_TRUE(j["figures"][0]["value"].is_null());
    EXPECT_EQ(j["figures"][0]["verdict"], "not measured");
    EXPECT_NE(render_markdown(t).find("no pty"), std::string::npos);
}

TEST(BenchFigures, Percentile99IsTheNearestRank) {
    std::vector<double> v;
    for (int i = 1; i <= 200; ++i)
        v.push_back(i);
    EXPECT_DOUBLE_EQ(*percentile(v, 99), 198.0);
    EXPECT_DOUBLE_EQ(*percentile(v, 50), 100.0);
    EXPECT_DOUBLE_EQ(*percentile({7.0}, 99), 7.0);
    EXPECT_FALSE(percentile({}, 99));
}

TEST(BenchFigures, GrowthDeviationIsTheWorstPerPixelTimeAgainstTheMean) {
    EXPECT_NEAR(*linear_deviation({1, 5, 12}, {0.01, 0.05, 0.12}), 0.0, 1e-12);
    // 1.0, 1.0 and 1.3 ms/MP: mean 1.1, worst 0.3/1.1 above it.
    EXPECT_NEAR(*linear_deviation({1, 5, 10}, {0.001, 0.005, 0.013}), 0.2 / 1.1, 1e-9);
    EXPECT_FALSE(linear_deviation({5}, {0.05}));
}

TEST(BenchFigures, TheMarkdownShowsEachFigureBesideItsGoalAndTheMachine) {
    Table t;
    t.machine.nproc = 2;
    t.machine.cpu_model = "AMD EPYC";
    t.machine.load_start = {1.5, 2.0, 2.5};
    t.machine.git_revision = "abc1234";
    t.figures.push_back(judged("startup", "start-up", "≤ 1 s", 1.4, 1.0, true, "1.400 s", "n 1"));
    const std::string md = render_markdown(t);
    EXPECT_NE(md.find("| start-up | 1.400 s | ≤ 1 s | **FAIL** | n 1 |"), std::string::npos) << md;
    EXPECT_NE(md.find("2 × AMD EPYC"), std::string::npos);
    EXPECT_NE(md.find("1.5 / 2 / 2.5"), std::string::npos);
    EXPECT_NE(md.find("abc1234"), std::string::npos);
}

TEST(BenchFigures, AnyDroppedFrameFailsTheDropFreeFigure) {
    RunResults r;
    r.nproc = 2;
    r.encoders.rounds = {{{1, 10.0, 100, 10.0, 0}, {2, 18.0, 180, 10.0, 0}},
                         {{1, 10.0, 100, 10.0, 0}, {2, 20.0, 200, 10.0, 0}}};
    ThroughputResult t;
    t.frames_per_s = 18.9;
    t.window_fps = {18.9};
    t.seconds = 10;
    t.dropped_total = 1;
    r.throughput = t;
    const auto f = figures(r);
    ASSERT_EQ(f.size(), 9u);
    EXPECT_EQ(f[0].key, "pipeline_ratio");
    EXPECT_EQ(f[0].verdict, Verdict::Pass);  // 18.9 / 19.0, the mean of the turns
    EXPECT_NE(f[0].measured.find("0.995"), std::string::npos) << f[0].measured;
    EXPECT_EQ(f[1].key, "drop_free");
    EXPECT_EQ(f[1].verdict, Verdict::Fail);
    EXPECT_EQ(f[2].key, "encoder_scaling");
    EXPECT_EQ(f[2].verdict, Verdict::Pass);         // 1.9
    EXPECT_EQ(f[3].verdict, Verdict::NotMeasured);  // no cycle timed
    EXPECT_EQ(f[4].verdict, Verdict::NotMeasured);  // no reaction run
}

TEST(BenchFigures, TheDetailsNameTheCycleCeilingAndTheCpuPerFrameOfBothSides) {
    RunResults r;
    r.nproc = 2;
    // 1 worker: 100 frames for 1.5 s of CPU; 2 workers: 200 frames for 3.2 s.
    r.encoders.rounds = {{{1, 10.0, 100, 10.0, 0, 1.5}, {2, 20.0, 200, 10.0, 0, 3.2}}};
    ThroughputResult t;
    t.saved = 260;
    t.seconds = 10;
    t.cpu_s = 2.6;  // 10 ms per frame
    t.cycle_period_ms = {150.0, 150.0, 160.0};
    t.thread_cpu_s = {{"fg-encode-0", 1.2}, {"firegimbal", 0.1}};
    r.throughput = t;
    const auto d = details(r);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_NE(d[0].find("cycles 150.0 ms apart"), std::string::npos) << d[0];
    EXPECT_NE(d[0].find("more than 26.7 frames/s"), std::string::npos) << d[0];
    EXPECT_NE(d[1].find("the daemon 10.0 ms (0.26 of a core"), std::string::npos) << d[1];
    EXPECT_NE(d[1].find("1 worker(s) 15.0 ms"), std::string::npos) << d[1];
    EXPECT_NE(d[1].find("2 worker(s) 16.0 ms"), std::string::npos) << d[1];
    // 10 ms per frame at the best layout's 20 frames/s: 0.2 cores.
    EXPECT_NE(d[1].find("need 0.20 of the 2 cores"), std::string::npos) << d[1];
    EXPECT_NE(d[2].find("fg-encode-0 12.0; firegimbal 1.0;"), std::string::npos) << d[2];
    Table table;
    table.details = d;
    EXPECT_NE(render_markdown(table).find("- cycles 150.0 ms apart"), std::string::npos);
    EXPECT_EQ(to_json(table)["details"].size(), 3u);
}

TEST(BenchFigures, NoDetailsWithoutADaemonRun) {
    EXPECT_TRUE(details(RunResults{}).empty());
}

}  // namespace
}  // namespace fg::bench
