// The figures about the host's resources and time: idle CPU, memory, growth, start-up.
#include <algorithm>

#include "tools/bench_table/bench_report.hpp"

namespace fg::bench {

Figure idle_figure(const RunResults& r) {
    const char* goal = "≤ 0.2 % of one core";
    if (!r.reaction) return not_measured("idle_cpu", "idle CPU", goal, "the pty run did not run");
    const ReactionResult& x = *r.reaction;
    return judged("idle_cpu", "idle CPU", goal, x.idle_cpu_percent, 0.2, true,
                  fmt("%.3f %% of one core over %.1f s", x.idle_cpu_percent, x.idle_seconds),
                  "paused (Command pause), connected, the harness streaming 20 telemetry "
                  "lines/s over the pty, Status every 30 s (the default); utime + stime of the "
                  "daemon from /proc, so no simulator is counted");
}

Figure memory_figure(const RunResults& r) {
    const char* goal = "≤ encoder working set + queued frames + 64 MB; flat over 10 min";
    if (!r.throughput)
        return not_measured("memory", "memory", goal, "the daemon's run did not run");
    const ThroughputResult& t = *r.throughput;
    std::vector<double> window;
    const double from = t.startup_s + r.lengths.warmup_s;
    for (const auto& s : t.rss_mib)
        if (s.t_s >= from) window.push_back(s.value);
    if (window.empty()) return not_measured("memory", "memory", goal, "no RSS sample");
    const double steady = *percentile(window, 50);
    const double bound = r.encoders.working_set_mib + t.queued_mib_max + 64.0;
    const soak::FlatVerdict flat = soak::judge_flat(t.rss_mib, soak::FlatRule{from, 10, 4.0, 3.0});
    Figure f = judged(
        "memory", "memory", goal, steady, bound, true,
        fmt("RSS %.0f MiB (median of the window) ≤ bound %.0f MiB = working set %.0f + queued "
            "%.0f + 64",
            steady, bound, r.encoders.working_set_mib, t.queued_mib_max) +
            (flat.judged
                 ? fmt("; rise %.1f MiB over the window (allowed %.1f)", flat.rise, flat.allowed)
                 : std::string("; flatness not judged (too few samples)")),
        fmt("the throughput run's RSS once a second in its windows; the working set is the "
            "in-process pool's peak RSS gain (its encoders and in-flight frames, default "
            "encoder); flat is judged over %.0f windows of %.0f s, not 10 minutes (a 10-minute "
            "run: make soak DURATION=10m)",
            static_cast<double>(r.lengths.rounds), r.lengths.measure_s));
    if (flat.judged && !flat.flat) f.verdict = Verdict::Fail;
    return f;
}

namespace {

std::string growth_text(const char* format_name, const std::vector<GrowthPoint>& g) {
    std::string s = format_name;
    for (const auto& p : g)
        s += fmt(" %.2f MP %.1f ms (%.2f ms/MP);", p.megapixels, p.seconds_per_frame * 1e3,
                 p.seconds_per_frame * 1e3 / p.megapixels);
    return s;
}

std::optional<double> deviation(const std::vector<GrowthPoint>& g) {
    std::vector<double> mp, s;
    for (const auto& p : g) {
        mp.push_back(p.megapixels);
        s.push_back(p.seconds_per_frame);
    }
    return linear_deviation(mp, s);
}

}  // namespace

Figure growth_figure(const RunResults& r) {
    const char* goal = "linear in pixels ± 15 %";
    const auto mono = deviation(r.growth.mono8);
    const auto rgb = deviation(r.growth.rgb8);
    if (!mono || !rgb) return not_measured("growth", "growth", goal, "fewer than two sizes");
    const double worst = std::max(*mono, *rgb);
    return judged("growth", "growth", goal, worst, 0.15, true,
                  fmt("largest deviation of ms/MP from its mean %.1f %% (Mono8 %.1f %%, RGB8 "
                      "%.1f %%): ",
                      worst * 100, *mono * 100, *rgb * 100) +
                      growth_text("Mono8", r.growth.mono8) + " " +
                      growth_text("RGB8", r.growth.rgb8),
                  "one JxlFrameEncoder, one thread, the default encoder; each size a centre crop "
                  "of one render of the simulated scene at the largest size (the same detail "
                  "per pixel); median of the repeats");
}

Figure startup_figure(const RunResults& r) {
    const char* goal = "≤ 1 s";
    if (!r.throughput)
        return not_measured("startup", "start-up", goal, "the daemon's run did not run");
    return judged("startup", "start-up", goal, r.throughput->startup_s, 1.0, true,
                  fmt("%.3f s (n = 1)", r.throughput->startup_s),
                  "spawn of firegimbal --sim (4 cameras " + size_text(r) +
                      ", interval 0, the simulated gimbal standing at the pointed "
                      "heading) -> its first CamEvent received from the broker");
}

}  // namespace fg::bench
