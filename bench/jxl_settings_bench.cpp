// Which JPEG XL settings a smoke-detecting tower should store (issue 12 item 5): lossless
// (our fast encoder; libjxl 0.7 efforts 1-3), lossy libjxl (distance 0.5 / 1.0 / 1.5 x
// effort 3 / 5 / 7) and baseline JPEG q90 (libjpeg-turbo), on the simulator's scene with a
// faint plume and on the same with sensor noise (bench/settings_frames.hpp), Mono8 and RGB8
// 2464x2056, one thread each, the daemon's encoder code.
//
// Per frame: bytes, CPU ms (this thread's CPU time: the machine is shared), the decoded
// frame's largest error and what it kept of the plume. Then per tower cycle (one RGB8 and
// three Mono8 cameras on two cores): frames/s and bytes. The tables print after the
// benchmarks' own output; results and the decision: docs/performance.md, last section.
// Under FG_BENCH_SMOKE the frames are 616x514 and every setting runs once (make test).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bench/bench_seconds.hpp"
#include "bench/settings_codecs.hpp"
#include "bench/settings_frames.hpp"
#include "io/jxl_encoder.hpp"
#include "io/malloc_tuning.hpp"

namespace fg::bench {
namespace {

bool smoke() {
    return std::getenv("FG_BENCH_SMOKE") != nullptr;
}

const SettingsFrame& frame_for(bool noisy, PixelFormat format) {
    static std::map<std::pair<bool, PixelFormat>, SettingsFrame> frames;
    auto it = frames.find({noisy, format});
    if (it == frames.end()) {
        const std::uint32_t w = smoke() ? 616 : 2464;
        const std::uint32_t h = smoke() ? 514 : 2056;
        it = frames.emplace(std::pair{noisy, format}, make_settings_frame(format, w, h, noisy))
                 .first;
    }
    return it->second;
}

std::vector<CodecSetting> settings_list() {
    std::vector<CodecSetting> list{{Codec::FastLossless, 0, 1, 0}};
    for (int effort : {1, 2, 3})
        list.push_back({Codec::Libjxl, 0, effort, 0});
    for (int effort : {3, 5, 7})
        for (double distance : {0.5, 1.0, 1.5})
            list.push_back({Codec::Libjxl, distance, effort, 0});
    list.push_back({Codec::Jpeg, 0, 0, 90});
    return list;
}

struct Measured {
    std::size_t bytes = 0;
    double cpu_ms = 0;
    Fidelity fidelity;
};

/// Keyed by scene (noisy), index in settings_list(), format; the last (longest) run of each
/// benchmark wins.
using ResultKey = std::tuple<bool, std::size_t, PixelFormat>;
std::map<ResultKey, Measured>& results() {
    static std::map<ResultKey, Measured> r;
    return r;
}

double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

/// One codec on one frame: encode (timed by the caller), then decode once to check it.
class Trial {
  public:
    Trial(const SettingsFrame& f, CodecSetting setting) : source_(f), setting_(setting) {
        frame_.camera = f.format == PixelFormat::Mono8 ? "NIR" : "RGB";
        frame_.format = f.format;
        frame_.width = f.width;
        frame_.height = f.height;
        frame_.rotate = Rotation::Ccw90;
        frame_.pixels.resize(f.pixels.size());
        std::memcpy(frame_.pixels.data(), f.pixels.data(), f.pixels.size());
    }

    std::size_t encode() {
        if (setting_.codec == Codec::Jpeg) {
            return jpeg_.encode(frame_.pixels.data(), frame_.width, frame_.height,
                                channels(frame_.format), setting_.quality);
        }
        const JxlSettings s{
            setting_.distance, setting_.effort,
            setting_.codec == Codec::FastLossless ? JxlEncoderKind::Fast : JxlEncoderKind::Libjxl};
        if (std::string err = jxl_.encode(frame_, s, out_); !err.empty()) {
            throw std::runtime_error(err);
        }
        return out_.size();
    }

    Fidelity check(std::size_t bytes) {
        const int ch = channels(frame_.format);
        const std::vector<std::uint8_t> decoded = setting_.codec == Codec::Jpeg
                                                      ? jpeg_.decode(jpeg_.data(), bytes)
                                                      : decode_jxl(out_, ch);
        if (decoded.size() != source_.pixels.size()) {
            throw std::runtime_error("decoded frame has the wrong size");
        }
        return measure_fidelity(source_, decoded);
    }

  private:
    const SettingsFrame& source_;
    CodecSetting setting_;
    Frame frame_;
    JxlFrameEncoder jxl_;
    JpegCodec jpeg_;
    std::vector<std::uint8_t> out_;
};

void run_setting(benchmark::State& state, bool noisy, PixelFormat format, std::size_t index) {
    const CodecSetting setting = settings_list()[index];
    Trial trial(frame_for(noisy, format), setting);
    std::size_t bytes = 0;
    const double start = thread_cpu_ms();
    for (auto _ : state) {
        bytes = trial.encode();
        benchmark::DoNotOptimize(bytes);
    }
    const double cpu_ms = (thread_cpu_ms() - start) / static_cast<double>(state.iterations());
    const Fidelity fid = trial.check(bytes);
    const bool lossless = setting.codec == Codec::FastLossless ||
                          (setting.codec == Codec::Libjxl && setting.distance == 0);
    if (lossless && fid.max_error != 0) {
        state.SkipWithError("lossless output does not decode to the input pixels");
        return;
    }
    results()[{noisy, index, format}] = {bytes, cpu_ms, fid};
    state.counters["bytes"] = static_cast<double>(bytes);
    state.counters["cpu_ms"] = cpu_ms;
    state.counters["max_err"] = fid.max_error;
    state.counters["plume_kept"] = fid.plume_kept;
    state.counters["plume_err"] = fid.plume_error;
    state.counters["plume_err_4x4"] = fid.plume_error_4x4;
}

void register_all() {
    for (bool noisy : {false, true}) {
        for (std::size_t i = 0; i < settings_list().size(); ++i) {
            for (PixelFormat format : {PixelFormat::Mono8, PixelFormat::RGB8}) {
                std::string name = std::string(noisy ? "noisy/" : "scene/") +
                                   (format == PixelFormat::Mono8 ? "Mono8/" : "RGB8/") +
                                   settings_list()[i].name();
                std::replace(name.begin(), name.end(), ' ', '_');
                benchmark::RegisterBenchmark(name.c_str(), run_setting, noisy, format, i)
                    ->Unit(benchmark::kMillisecond)
                    ->MinWarmUpTime(bench_seconds(0.2))
                    ->MinTime(bench_seconds(1.0));
            }
        }
    }
}

void print_frame_table() {
    std::printf(
        "\n| frame | format | setting | bytes | CPU ms | max err DN | RMS err DN | "
        "plume kept | plume err | plume err 4x4 |\n| --- | --- | --- | --- | --- | --- | "
        "--- | --- | --- | --- |\n");
    for (const auto& [key, m] : results()) {
        const auto& [noisy, index, format] = key;
        const std::string name = settings_list()[index].name();
        std::printf("| %s | %s | %s | %zu | %.1f | %d | %.2f | %.3f | %.3f | %.3f |\n",
                    noisy ? "noisy" : "scene", format == PixelFormat::Mono8 ? "Mono8" : "RGB8",
                    name.c_str(), m.bytes, m.cpu_ms, m.fidelity.max_error, m.fidelity.rms_error,
                    m.fidelity.plume_kept, m.fidelity.plume_error, m.fidelity.plume_error_4x4);
    }
}

/// One RGB8 and three Mono8 cameras, two single-threaded workers, one frame per camera at a
/// time (the encoder pool): a cycle needs (t_rgb + 3 t_mono) / 2 of CPU and no less than
/// t_rgb (the RGB camera's frames are encoded one after the other).
void print_cycle_table() {
    std::printf(
        "\n| frame | setting | cycle CPU ms | 4-camera frames/s on 2 cores | "
        "MB per cycle | MB per 12-stop sweep |\n| --- | --- | --- | --- | --- | --- |\n");
    for (const auto& [key, rgb] : results()) {
        const auto& [noisy, index, format] = key;
        if (format != PixelFormat::RGB8) continue;
        const auto mono_it = results().find({noisy, index, PixelFormat::Mono8});
        if (mono_it == results().end()) continue;
        const Measured& mono = mono_it->second;
        const double cycle_cpu = rgb.cpu_ms + 3 * mono.cpu_ms;
        const double cycle_ms = std::max({cycle_cpu / 2, rgb.cpu_ms, mono.cpu_ms});
        const double cycle_mb = static_cast<double>(rgb.bytes + 3 * mono.bytes) / 1e6;
        std::printf("| %s | %s | %.0f | %.1f | %.2f | %.1f |\n", noisy ? "noisy" : "scene",
                    settings_list()[index].name().c_str(), cycle_cpu, 4000.0 / cycle_ms, cycle_mb,
                    12 * cycle_mb);
    }
}

}  // namespace
}  // namespace fg::bench

int main(int argc, char** argv) {
    // As the daemon does at start-up: libjxl's large buffers are reused, not page-faulted.
    fg::tune_malloc_for_large_frames();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    fg::bench::register_all();
    try {
        benchmark::RunSpecifiedBenchmarks();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "jxl_settings_bench: %s\n", e.what());
        return 1;
    }
    benchmark::Shutdown();
    fg::bench::print_frame_table();
    fg::bench::print_cycle_table();
    return 0;
}
