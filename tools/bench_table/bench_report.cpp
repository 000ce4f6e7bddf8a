#include "tools/bench_table/bench_report.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

namespace fg::bench {

std::string fmt(const char* format, double a, double b, double c, double d) {
    char buf[256];
    std::snprintf(buf, sizeof buf, format, a, b, c, d);
    return buf;
}

std::string size_text(const RunResults& r) {
    return fmt("%.0f×%.0f", r.width, r.height);
}

namespace {

struct Denominator {
    double fps = 0.0;
    std::size_t layout = 0;
};

std::size_t layouts(const EncoderRuns& e) {
    return e.rounds.empty() ? 0 : e.rounds.front().size();
}

Denominator best_layout(const EncoderRuns& e) {
    Denominator d;
    for (std::size_t i = 0; i < layouts(e); ++i) {
        if (layout_fps(e, i) > d.fps) d = {layout_fps(e, i), i};
    }
    return d;
}

std::pair<double, double> layout_range(const EncoderRuns& e, std::size_t i) {
    double lo = e.rounds.front().at(i).frames_per_s;
    double hi = lo;
    for (const auto& round : e.rounds) {
        lo = std::min(lo, round.at(i).frames_per_s);
        hi = std::max(hi, round.at(i).frames_per_s);
    }
    return {lo, hi};
}

std::string denominator_text(const EncoderRuns& e, const Denominator& d) {
    const auto [lo, hi] = layout_range(e, d.layout);
    return fmt("in-process pool %.2f frames/s at %.0f workers (mean of %.0f turns", d.fps,
               e.rounds.front()[d.layout].workers, static_cast<double>(e.rounds.size())) +
           fmt(", %.2f to %.2f)", lo, hi);
}

// Each daemon window against the best layout's turns just before and after it.
std::string window_ratios(const RunResults& r, const Denominator& d) {
    const auto& fps = r.throughput->window_fps;
    if (fps.empty() || r.encoders.rounds.size() < fps.size() + 1) return "";
    double lo = 1e300;
    double hi = 0.0;
    for (std::size_t k = 0; k < fps.size(); ++k) {
        const double pool = (r.encoders.rounds[k][d.layout].frames_per_s +
                             r.encoders.rounds[k + 1][d.layout].frames_per_s) /
                            2.0;
        const double ratio = pool > 0 ? fps[k] / pool : 0.0;
        lo = std::min(lo, ratio);
        hi = std::max(hi, ratio);
    }
    return fmt("; each window against the turns around it %.3f to %.3f", lo, hi);
}

std::vector<Figure> throughput_figures(const RunResults& r) {
    const char* pipe = "pipeline ratio";
    const char* drop = "drop-free throughput";
    if (!r.throughput || layouts(r.encoders) == 0) {
        return {not_measured("pipeline_ratio", pipe, "≥ 0.95", "the daemon's run did not run"),
                not_measured("drop_free", drop, "≥ 0.95, 0 dropped", "as above")};
    }
    const ThroughputResult& t = *r.throughput;
    const Denominator d = best_layout(r.encoders);
    const double ratio = d.fps > 0 ? t.frames_per_s / d.fps : 0.0;
    const std::string daemon =
        fmt("daemon %.2f frames/s (%.0f saved in %.0f windows, %.1f s)", t.frames_per_s,
            static_cast<double>(t.saved), static_cast<double>(t.window_fps.size()), t.seconds);
    Figure p = judged("pipeline_ratio", pipe, "≥ 0.95", ratio, 0.95, false,
                      fmt("%.3f", ratio) + ": " + daemon + " ÷ " + denominator_text(r.encoders, d) +
                          window_ratios(r, d),
                      "4 sim cameras (1 RGB8, 3 Mono8) " + size_text(r) +
                          ", interval 0, no settle frames, pointed and still, telemetry " +
                          std::to_string(r.telemetry_hz) +
                          " lines/s (a still line up to 100 ms old starts a cycle), CamEvents to a "
                          "private mosquitto; both sides write, fsync and rename each file the "
                          "same way (EncoderPool) on the same disk");
    Figure f =
        judged("drop_free", drop, "≥ 0.95 of the denominator, 0 dropped", ratio, 0.95, false,
               fmt("%.3f of the denominator, %.0f dropped in the windows (%.0f since start), "
                   "%.0f cycles waited for the encoders",
                   ratio, static_cast<double>(t.dropped), static_cast<double>(t.dropped_total),
                   static_cast<double>(t.backlog_waits)),
               "the same run as the pipeline ratio: back-pressure is on by default "
               "([capture] backlog_wait_s = 10)");
    if (t.dropped_total > 0) f.verdict = Verdict::Fail;
    return {p, f};
}

Figure scaling_figure(const RunResults& r) {
    const char* name = "encoder scaling";
    if (layouts(r.encoders) < 2)
        return not_measured("encoder_scaling", name, "≥ 1.8 on 2 cores", "fewer than 2 layouts");
    const double one = layout_fps(r.encoders, 0);
    const double two = layout_fps(r.encoders, 1);
    const double ratio = one > 0 ? two / one : 0.0;
    std::string note =
        "the in-process EncoderPool, same 4 frames, each layout's mean over the turns around "
        "the daemon's windows";
    if (r.nproc != 2) note += "; this machine has " + std::to_string(r.nproc) + " cores";
    return judged("encoder_scaling", name, "≥ 1.8 on 2 cores", ratio, 1.8, false,
                  fmt("%.2f (2 workers %.2f frames/s ÷ 1 worker %.2f)", ratio, two, one), note);
}

Figure percentile_figure(const char* key, const char* name, const char* goal, double limit,
                         const std::vector<double>& ms, const std::string& how) {
    const auto p99 = percentile(ms, 99);
    if (!p99) return not_measured(key, name, goal, "no cycle was timed: " + how);
    return judged(key, name, goal, *p99, limit, true,
                  fmt("p99 %.3f ms (p50 %.3f, max %.3f, n = %.0f)", *p99, *percentile(ms, 50),
                      *std::max_element(ms.begin(), ms.end()), static_cast<double>(ms.size())),
                  how);
}

}  // namespace

double layout_fps(const EncoderRuns& e, std::size_t i) {
    double sum = 0.0;
    for (const auto& round : e.rounds)
        sum += round.at(i).frames_per_s;
    return e.rounds.empty() ? 0.0 : sum / static_cast<double>(e.rounds.size());
}

std::vector<Figure> figures(const RunResults& r) {
    std::vector<Figure> out = throughput_figures(r);
    out.push_back(scaling_figure(r));
    out.push_back(percentile_figure(
        "cycle_overhead", "cycle overhead", "p99 ≤ 5 ms", 5.0,
        r.throughput ? r.throughput->overhead_ms : std::vector<double>{},
        "stationary to every kept frame enqueued minus the settle waits, the daemon's "
        "\"cycle N timing\" debug line, cycles of the throughput run's windows"));
    Figure react = percentile_figure(
        "reaction_latency", "reaction latency", "p99 ≤ 1 ms", 1.0,
        r.reaction ? r.reaction->reaction_ms : std::vector<double>{},
        "the harness is the motor controller on a pty: the line completing the stationary rule "
        "written -> the daemon's first trigger (its log's Unix µs), 4 sim cameras " +
            size_text(r) + " capturing back to back");
    if (r.reaction && !r.reaction->in_daemon_ms.empty()) {
        react.note += fmt("; inside the daemon alone (handler start -> trigger) p99 %.3f ms",
                          *percentile(r.reaction->in_daemon_ms, 99));
    }
    out.push_back(react);
    out.push_back(idle_figure(r));
    out.push_back(memory_figure(r));
    out.push_back(growth_figure(r));
    out.push_back(startup_figure(r));
    return out;
}

}  // namespace fg::bench
