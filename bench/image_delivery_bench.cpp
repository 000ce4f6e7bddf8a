// The tower's CPU cost of [delivery] mode = full per saved frame (issue 14), for files of
// the sizes the simulator's 5 MP scene saves losslessly (docs/delivery.md): the worker's
// read-back and SHA-256 of the file, the chunk records journaled (one write, one fsync),
// and each chunk read from the file and framed with its header line on the control
// thread. Paho's own work sending the bytes (its thread, the socket) is not included.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "bench/bench_seconds.hpp"
#include "core/chunk_record.hpp"
#include "core/image_chunk.hpp"
#include "core/outbox.hpp"
#include "io/outbox_store.hpp"
#include "io/stored_file.hpp"

namespace {

constexpr std::uint64_t kChunkBytes = 256 * 1024;

struct Scratch {
    std::filesystem::path dir;
    explicit Scratch(std::size_t bytes) {
        char tmpl[] = "/tmp/fg-bench-delivery-XXXXXX";
        dir = ::mkdtemp(tmpl);
        std::filesystem::create_directories(dir / "images" / "RGB");
        std::mt19937 gen(7);
        std::string data(bytes, '\0');
        for (char& c : data)
            c = static_cast<char>(gen() & 0xff);
        std::ofstream(dir / "images" / "RGB" / "1.jxl", std::ios::binary) << data;
    }
    ~Scratch() { std::filesystem::remove_all(dir); }
};

void full_delivery_per_frame(benchmark::State& state) {
    const auto bytes = static_cast<std::size_t>(state.range(0));
    Scratch scratch(bytes);
    const auto root = scratch.dir / "images";
    fg::OutboxStore journal(scratch.dir / "outbox");
    std::uint64_t seq = 1;
    for (auto _ : state) {
        auto opened = fg::open_stored_file(root, "RGB/1.jxl");
        const fg::StoredRead hash = fg::sha256_of_stored(std::get<fg::StoredFile>(opened));
        const auto records = fg::chunk_records("RGB/1.jxl", bytes, kChunkBytes, hash.bytes);
        std::vector<fg::OutboxMessage> messages;
        for (const auto& r : records)
            messages.push_back({seq++, "GGS/FWT/T01/Image/RGB", fg::encode_chunk_record(r)});
        benchmark::DoNotOptimize(journal.append_all(messages));
        for (std::size_t i = 0; i < records.size(); ++i) {
            const fg::ChunkRecord& r = records[i];
            auto file = fg::open_stored_file(root, r.file);
            const auto span = fg::chunk_span(r.index, r.bytes, r.chunk_bytes);
            const fg::StoredRead data =
                fg::read_stored_range(std::get<fg::StoredFile>(file), span.offset, span.size);
            benchmark::DoNotOptimize(fg::encode_chunk(fg::chunk_header(r, "T01"), data.bytes));
            benchmark::DoNotOptimize(journal.remove(messages[i].seq));  // as each ack does
        }
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
    state.counters["chunks_per_frame"] = static_cast<double>(fg::chunk_count(bytes, kChunkBytes));
}

// 0.58 MB: a Mono8 5 MP frame of the scene, lossless; 1.75 MB: an RGB8 one.
BENCHMARK(full_delivery_per_frame)
    ->Arg(580'000)
    ->Arg(1'750'000)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(fg::bench_seconds(2.0));

}  // namespace

BENCHMARK_MAIN();
