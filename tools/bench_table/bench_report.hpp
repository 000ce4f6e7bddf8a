#pragma once
// fg-bench-table: the nine figures of issue 12 from the runs' results, each beside its goal.
// Pure (apart from formatting numbers): tests/unit/bench_figures_test.cpp covers it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/bench_table/bench_figures.hpp"
#include "tools/bench_table/daemon_run.hpp"
#include "tools/bench_table/encoder_run.hpp"

namespace fg::bench {

/// The in-process pool at 1 and 2 workers, measured before the daemon's first window, between
/// its windows and after its last: rounds[k] is the k-th turn, one PoolRun per layout.
struct EncoderRuns {
    std::vector<std::vector<PoolRun>> rounds;
    double working_set_mib = 0.0;  ///< peak RSS gain of the pool runs (encoders + in-flight)
};

struct GrowthRuns {
    std::vector<GrowthPoint> mono8;
    std::vector<GrowthPoint> rgb8;
};

struct RunResults {
    EncoderRuns encoders;
    std::optional<ThroughputResult> throughput;
    std::optional<ReactionResult> reaction;
    GrowthRuns growth;
    RunLengths lengths;
    int nproc = 0;
    std::uint32_t width = 0;  ///< every camera's frame in the pool and daemon runs
    std::uint32_t height = 0;
    int telemetry_hz = 20;  ///< the --sim daemon's simulated controller, lines a second
};

std::vector<Figure> figures(const RunResults& r);
/// Table::details: the throughput run's cycle spacing and CPU (bench_details.cpp).
std::vector<std::string> details(const RunResults& r);

/// The figures of bench_report_host.cpp: idle CPU, memory, growth, start-up.
Figure idle_figure(const RunResults& r);
Figure memory_figure(const RunResults& r);
Figure growth_figure(const RunResults& r);
Figure startup_figure(const RunResults& r);
/// "2464×2056": the runs' frame size.
std::string size_text(const RunResults& r);
/// snprintf with up to four numbers.
std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0);

/// The mean frames/s of layout i over the rounds.
double layout_fps(const EncoderRuns& e, std::size_t i);

}  // namespace fg::bench
