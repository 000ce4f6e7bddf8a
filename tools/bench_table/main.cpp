// fg-bench-table: `make bench`'s table (docs/performance.md, The bench table). Runs the
// in-process encoder pool, the real daemon against a private mosquitto, the daemon with the
// harness as its motor controller, and the growth encodes; writes bench-table.md and
// bench-table.json into --out and prints the Markdown.
//
//   fg-bench-table --out build/bench [--quick] [--size WxH] [--telemetry-hz N]
//
// --size: every camera's frame in the pool and daemon runs (default 2464x2056): a larger
// frame makes the encoders the limit instead of the capture cycle (docs/performance.md).
// --telemetry-hz: the --sim daemon's controller, lines a second (default 20, the simulator's
// and a typical controller's): a cycle held still triggers once a line, so at 20 lines/s
// four cameras cannot save more than 80 frames/s; a faster stream shows the pipeline alone.
//
// FG_BENCH_SMOKE set (the ctest smoke pass): tiny frames and seconds-long runs, so the
// harness is exercised end to end; its numbers mean nothing. Exit 0 when the table was
// written, whatever the verdicts; 1 on a harness error; 64 on bad arguments.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <tuple>

#include "io/jxl_encoder.hpp"
#include "io/malloc_tuning.hpp"
#include "tools/bench_table/bench_report.hpp"
#include "tools/bench_table/machine_info.hpp"

namespace fs = std::filesystem;
using namespace fg::bench;

namespace {

struct Mode {
    std::string name = "full";
    RunLengths lengths;
    double pool_warmup_s = 1.0;
    double pool_s = 6.0;
    std::uint32_t width = 2464, height = 2056;
    int telemetry_hz = 20;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> growth_sizes{
        {1232, 1028}, {2464, 2056}, {4000, 3000}};
    int growth_repeats = 5;
};

Mode mode_for(bool quick, bool smoke) {
    Mode m;
    if (quick) {
        m.name = "quick";
        m.lengths = {2, 4.0, 10.0, 15.0, 30.0};
        m.pool_s = 4.0;
        m.growth_repeats = 3;
    }
    if (smoke) {
        m.name = "smoke";
        m.lengths = {2, 1.0, 2.0, 3.0, 2.0};
        m.pool_warmup_s = 0.2;
        m.pool_s = 0.5;
        m.width = 320;
        m.height = 256;
        m.growth_sizes = {{160, 128}, {320, 256}, {640, 512}};
        m.growth_repeats = 1;
    }
    return m;
}

std::vector<PoolRun> pool_turn(const Mode& m, const std::vector<CameraFrame>& frames,
                               const fs::path& dir) {
    std::vector<PoolRun> turn;
    for (int workers = 1; workers <= 2; ++workers) {
        std::cerr << "fg-bench-table: in-process pool, " << workers << " worker(s)\n";
        turn.push_back(run_pool(frames, workers, m.pool_warmup_s, m.pool_s,
                                dir / ("pool-" + std::to_string(workers))));
    }
    return turn;
}

// Pool, daemon window, pool, daemon window, ..., pool: the ratios' two sides in turns.
void throughput_turns(const Mode& m, const fs::path& work, RunResults& r) {
    const auto frames = tower_frames(m.width, m.height);
    reset_own_peak_rss();
    const double baseline = own_peak_rss_mib().value_or(0.0);
    r.encoders.rounds.push_back(pool_turn(m, frames, work));
    std::cerr << "fg-bench-table: the daemon, --sim, throughput\n";
    ThroughputSession daemon(m.width, m.height, m.telemetry_hz, work / "throughput");
    for (int k = 0; k < m.lengths.rounds; ++k) {
        std::cerr << "fg-bench-table: the daemon's window " << k + 1 << "\n";
        daemon.window(m.lengths.warmup_s, m.lengths.measure_s);
        daemon.pause();
        r.encoders.rounds.push_back(pool_turn(m, frames, work));
    }
    r.throughput = daemon.finish();
    r.encoders.working_set_mib = own_peak_rss_mib().value_or(baseline) - baseline;
}

RunResults measure(const Mode& m, const fs::path& work) {
    RunResults r;
    r.lengths = m.lengths;
    r.width = m.width;
    r.height = m.height;
    r.telemetry_hz = m.telemetry_hz;
    r.nproc = static_cast<int>(std::thread::hardware_concurrency());
    throughput_turns(m, work, r);
    std::cerr << "fg-bench-table: the daemon on the harness's pty, reaction and idle\n";
    r.reaction = run_reaction(m.lengths, m.width, m.height, work / "reaction");
    std::cerr << "fg-bench-table: growth\n";
    r.growth.mono8 = growth(fg::PixelFormat::Mono8, m.growth_sizes, m.growth_repeats);
    r.growth.rgb8 = growth(fg::PixelFormat::RGB8, m.growth_sizes, m.growth_repeats);
    return r;
}

// "4928x4112" -> {4928, 4112}; nullopt unless both are in a camera's [16, 8192].
std::optional<std::pair<std::uint32_t, std::uint32_t>> parse_size(const std::string& s) {
    unsigned w = 0;
    unsigned h = 0;
    char end = 0;
    if (std::sscanf(s.c_str(), "%ux%u%c", &w, &h, &end) != 2) return std::nullopt;
    if (w < 16 || w > 8192 || h < 16 || h > 8192) return std::nullopt;
    return std::pair<std::uint32_t, std::uint32_t>{w, h};
}

void write_table(const Table& t, const fs::path& out) {
    const std::string md = render_markdown(t);
    std::ofstream(out / "bench-table.md") << md;
    std::ofstream(out / "bench-table.json") << to_json(t).dump(2) << "\n";
    std::cout << md;
}

}  // namespace

int main(int argc, char** argv) {
    fs::path out;
    bool quick = false;
    std::optional<std::pair<std::uint32_t, std::uint32_t>> size;
    std::optional<int> telemetry_hz;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else if (a == "--quick") {
            quick = true;
        } else if (a == "--size" && i + 1 < argc) {
            size = parse_size(argv[++i]);
            if (!size) {
                std::cerr << "fg-bench-table: --size '" << argv[i]
                          << "': expected WxH, each in [16, 8192] (a camera's limits)\n";
                return 64;
            }
        } else if (a == "--telemetry-hz" && i + 1 < argc) {
            const std::string v = argv[++i];
            const int hz = std::atoi(v.c_str());
            if (std::to_string(hz) != v || hz < 1 || hz > 1000) {
                std::cerr << "fg-bench-table: --telemetry-hz '" << v
                          << "': expected lines a second, an integer in [1, 1000] ([sim] "
                             "telemetry_hz)\n";
                return 64;
            }
            telemetry_hz = hz;
        } else {
            std::cerr << "fg-bench-table: unknown argument '" << a
                      << "': allowed --out DIR (required), --quick, --size WxH and "
                         "--telemetry-hz N\n";
            return 64;
        }
    }
    if (out.empty()) {
        std::cerr << "fg-bench-table: --out DIR is required\n";
        return 64;
    }
    try {
        fg::tune_malloc_for_large_frames();  // as the daemon does at start-up
        Mode m = mode_for(quick, std::getenv("FG_BENCH_SMOKE") != nullptr);
        if (size) std::tie(m.width, m.height) = *size;
        if (telemetry_hz) m.telemetry_hz = *telemetry_hz;
        fs::create_directories(out);
        Table t;
        t.machine.nproc = static_cast<int>(std::thread::hardware_concurrency());
        t.machine.cpu_model = cpu_model();
        t.machine.load_start = load_average();
        t.machine.date_utc = utc_now();
        t.machine.git_revision = git_revision(FG_SOURCE_DIR);
        t.machine.mode = m.name;
        t.machine.encoder = fg::jxl_encoder_name(default_jxl().encoder);
        const fs::path work = out / "work";
        fs::remove_all(work);
        const RunResults r = measure(m, work);
        fs::remove_all(work);
        t.machine.load_end = load_average();
        t.figures = figures(r);
        t.details = details(r);
        write_table(t, out);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "fg-bench-table: harness error: " << e.what() << "\n";
        return 1;
    }
}
