// Ingest throughput (issue 14): images/s and MB/s through one and two real
// firegimbal-ingest workers (--group, one archive) and a local mosquitto, the fake tower
// publishing FILES images of 1 MB in 256 KB chunks, each with its CamEvent, as fast as
// the broker acknowledges. One timed pass per worker count: from the first publish to
// the last file in the archive (manual time). The ratio two/one is printed at the end.
// Under FG_BENCH_SMOKE (make test) 8 files of 64 KB. Results: docs/ingest.md "Throughput".

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>

#include "ingest_layout.hpp"
#include "tests/support/ingest_tower.hpp"
#include "tests/support/mosquitto.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

bool smoke() {
    return std::getenv("FG_BENCH_SMOKE") != nullptr;
}

std::map<int, double> g_images_per_s;  // workers -> images/s, for the ratio

double one_pass(int workers, std::size_t files, std::size_t file_bytes, std::uint64_t chunk) {
    // Unlimited queues: a worker that falls behind must not make mosquitto drop messages.
    Mosquitto broker(
        Mosquitto::Options{false, true, {"max_queued_messages 0", "max_queued_bytes 0"}});
    broker.start();
    TempDir dir("fg-ingest-bench");
    const fs::path archive = dir.path() / "archive";
    std::vector<std::unique_ptr<IngestUnderTest>> running;
    for (int w = 0; w < workers; ++w) {
        const std::string name = "bench-" + std::to_string(w);
        running.push_back(std::make_unique<IngestUnderTest>(
            std::vector<std::string>{"-b", broker.uri(), "--archive", archive.string(), "--group",
                                     "bench", "--client-id", name},
            dir.path() / (name + ".log")));
        running.back()->start();
    }
    FakeTower tower("T01", chunk);
    tower.connect(broker.uri());
    std::vector<ImageId> ids;
    std::vector<std::pair<std::string, std::string>> messages;
    for (std::size_t i = 0; i < files; ++i) {
        ids.push_back(tower.add_file("RGB", 1765572000000 + static_cast<UnixMs>(i), file_bytes));
        messages.emplace_back(tower.cam_event_topic(), tower.cam_event(ids.back()));
        for (const auto& c : tower.chunks(ids.back()))
            messages.emplace_back(tower.image_topic(ids.back()), c);
    }
    const auto t0 = std::chrono::steady_clock::now();
    tower.publish_all(messages, 64);
    std::size_t next = 0;  // files arrive roughly in order: check from the first missing
    const bool done = wait_until(
        [&] {
            std::error_code ec;
            while (next < ids.size() && fs::exists(archive / ingest::archive_path(ids[next]), ec))
                ++next;
            return next == ids.size();
        },
        120s);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (auto& r : running)
        r->terminate();
    if (!done) throw std::runtime_error("ingest_bench: not every file arrived within 120 s");
    return seconds;
}

void BM_Ingest(benchmark::State& state) {
    const int workers = static_cast<int>(state.range(0));
    const std::size_t files = smoke() ? 8 : 200;
    const std::size_t bytes = smoke() ? 64 * 1024 : 1024 * 1024;
    const std::uint64_t chunk = smoke() ? 16 * 1024 : 256 * 1024;
    double seconds = 0;
    for (auto _ : state) {
        try {
            seconds = one_pass(workers, files, bytes, chunk);
        } catch (const std::exception& e) {
            state.SkipWithError(e.what());
            return;
        }
        state.SetIterationTime(seconds);
    }
    state.counters["files"] = double(files);
    state.counters["images_per_s"] = double(files) / seconds;
    state.counters["MB_per_s"] = double(files * bytes) / 1e6 / seconds;
    g_images_per_s[workers] = double(files) / seconds;
}

BENCHMARK(BM_Ingest)->ArgName("workers")->Arg(1)->Arg(2)->Iterations(1)->UseManualTime()->Unit(
    benchmark::kMillisecond);

}  // namespace
}  // namespace fg::test

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    const auto& r = fg::test::g_images_per_s;
    if (r.contains(1) && r.contains(2))
        std::printf("ingest: two workers / one worker = %.2f\n", r.at(2) / r.at(1));
    return 0;
}
