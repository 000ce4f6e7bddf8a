// The table's "where the daemon's time went" lines: the spacing of its cycles, its CPU per
// saved frame against the in-process pool's, and its CPU by thread, all from the throughput
// run's windows. They name the bottleneck behind the pipeline ratio.
#include <algorithm>
#include <utility>

#include "tools/bench_table/bench_report.hpp"

namespace fg::bench {

namespace {

// CPU ms per saved frame of layout i over every turn.
double pool_cpu_ms_per_frame(const EncoderRuns& e, std::size_t i) {
    double cpu = 0.0;
    double frames = 0.0;
    for (const auto& round : e.rounds) {
        cpu += round.at(i).cpu_s;
        frames += static_cast<double>(round.at(i).frames);
    }
    return frames > 0 ? cpu / frames * 1e3 : 0.0;
}

std::string cycles_line(const ThroughputResult& t) {
    const auto& p = t.cycle_period_ms;
    const double p50 = *percentile(p, 50);
    return fmt("cycles %.1f ms apart, trigger to the next cycle's trigger (p50; p10 %.1f, p90 "
               "%.1f, n = %.0f)",
               p50, *percentile(p, 10), *percentile(p, 90), static_cast<double>(p.size())) +
           fmt(": with one frame per camera a cycle, 4 cameras cannot save more than %.1f "
               "frames/s at that spacing, whatever the encoders do",
               4e3 / p50);
}

std::string cpu_line(const RunResults& r) {
    const ThroughputResult& t = *r.throughput;
    const double daemon_ms = t.cpu_s / static_cast<double>(t.saved) * 1e3;
    std::string s =
        fmt("CPU per saved frame: the daemon %.1f ms (%.2f of a core over the "
            "windows)",
            daemon_ms, t.seconds > 0 ? t.cpu_s / t.seconds : 0.0);
    if (!r.encoders.rounds.empty()) {
        for (std::size_t i = 0; i < r.encoders.rounds.front().size(); ++i)
            s += fmt(", the in-process pool at %.0f worker(s) %.1f ms",
                     r.encoders.rounds.front()[i].workers, pool_cpu_ms_per_frame(r.encoders, i));
    }
    double best = 0.0;
    for (std::size_t i = 0; !r.encoders.rounds.empty() && i < r.encoders.rounds.front().size(); ++i)
        best = std::max(best, layout_fps(r.encoders, i));
    return s + fmt("; at its own CPU per frame the daemon would need %.2f of the %.0f cores to "
                   "save what the best pool layout saved",
                   daemon_ms * best / 1e3, static_cast<double>(r.nproc));
}

std::string threads_line(const ThroughputResult& t) {
    std::vector<std::pair<double, std::string>> by_cpu;
    for (const auto& [name, seconds] : t.thread_cpu_s)
        by_cpu.emplace_back(seconds, name);
    std::sort(by_cpu.rbegin(), by_cpu.rend());
    std::string s = "the daemon's CPU by thread, % of one core over the windows:";
    for (const auto& [seconds, name] : by_cpu)
        s += " " + name + fmt(" %.1f;", t.seconds > 0 ? seconds / t.seconds * 100.0 : 0.0);
    return s;
}

}  // namespace

std::vector<std::string> details(const RunResults& r) {
    std::vector<std::string> out;
    if (!r.throughput || r.throughput->saved == 0) return out;
    if (!r.throughput->cycle_period_ms.empty()) out.push_back(cycles_line(*r.throughput));
    out.push_back(cpu_line(r));
    if (!r.throughput->thread_cpu_s.empty()) out.push_back(threads_line(*r.throughput));
    return out;
}

}  // namespace fg::bench
