// JPEG XL encoding of full 5 MP frames (2464x2056, the tower cameras' sensor), one thread per
// encoder unless stated. Numbers and their interpretation: docs/encoding.md.
//
// FG_NO_MALLOC_TUNING=1 in the environment skips tune_malloc_for_large_frames(), to measure
// what the mallopt settings are worth.

#include <benchmark/benchmark.h>
#include <jxl/encode.h>
#include <jxl/thread_parallel_runner.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "bench/bench_seconds.hpp"
#include "io/jxl_encoder.hpp"
#include "io/malloc_tuning.hpp"

namespace fg {
namespace {

constexpr std::uint32_t kWidth = 2464;
constexpr std::uint32_t kHeight = 2056;
// The first frames pay page faults and one-time libjxl set-up: warm up, then time several.
constexpr double kWarmUpS = 0.5;
constexpr double kMinTimeS = 2.0;

/// A landscape-like frame: smooth sky, textured ground, sensor noise. Neither flat (too easy)
/// nor random (incompressible), so timings resemble real frames.
Frame make_scene(PixelFormat format, Rotation rotate) {
    Frame f;
    f.camera = "RGB";
    f.format = format;
    f.width = kWidth;
    f.height = kHeight;
    f.rotate = rotate;
    const int ch = channels(format);
    f.pixels.resize(std::size_t{kWidth} * kHeight * static_cast<std::size_t>(ch));
    const std::uint32_t horizon = kHeight / 2;
    std::uint32_t rng = 12345;
    std::size_t i = 0;
    for (std::uint32_t y = 0; y < kHeight; ++y) {
        for (std::uint32_t x = 0; x < kWidth; ++x) {
            rng = rng * 1664525u + 1013904223u;
            const int noise = static_cast<int>((rng >> 24) % 5) - 2;  // +-2 DN sensor noise
            int base = y < horizon ? 200 - static_cast<int>(y * 60 / horizon)
                                   : 90 + static_cast<int>(((x / 7) ^ (y / 5)) % 40);
            for (int c = 0; c < ch; ++c) {
                int v = base + noise - c * 25;
                f.pixels[i++] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
            }
        }
    }
    return f;
}

JxlSettings settings_for(int mode) {
    return mode == 0 ? JxlSettings{0.0, 1} : JxlSettings{1.0, 3};
}

// Args: {format 0 = Mono8 | 1 = RGB8, mode 0 = lossless e1 | 1 = distance 1.0 e3,
//        rotate 0 = none | 1 = ccw90 metadata}
void BM_EncodeOneFrame(benchmark::State& state) {
    const Frame frame = make_scene(state.range(0) == 0 ? PixelFormat::Mono8 : PixelFormat::RGB8,
                                   state.range(2) == 0 ? Rotation::None : Rotation::Ccw90);
    const JxlSettings settings = settings_for(static_cast<int>(state.range(1)));
    JxlFrameEncoder encoder;
    std::size_t bytes = 0;
    for (auto _ : state) {
        EncodeResult r = encoder.encode(frame, settings);
        if (!r.ok()) {
            state.SkipWithError(r.error.c_str());
            return;
        }
        bytes = r.bytes.size();
        benchmark::DoNotOptimize(r.bytes.data());
    }
    state.counters["MB_out"] = static_cast<double>(bytes) / 1e6;
    state.counters["ratio"] = static_cast<double>(frame.pixels.size()) / static_cast<double>(bytes);
}
BENCHMARK(BM_EncodeOneFrame)
    ->ArgNames({"rgb", "lossy", "rot"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinWarmUpTime(bench_seconds(kWarmUpS))
    ->MinTime(bench_seconds(kMinTimeS));

constexpr int kFramesPerIteration = 4;

// Throughput of N workers, each with its own single-threaded encoder (the pool's design).
// Args: {workers, format 0 = Mono8 | 1 = RGB8}
void BM_WorkersThroughput(benchmark::State& state) {
    const int workers = static_cast<int>(state.range(0));
    const Frame frame =
        make_scene(state.range(1) == 0 ? PixelFormat::Mono8 : PixelFormat::RGB8, Rotation::Ccw90);
    std::vector<std::unique_ptr<JxlFrameEncoder>> encoders;
    for (int w = 0; w < workers; ++w)
        encoders.push_back(std::make_unique<JxlFrameEncoder>());
    for (auto _ : state) {
        std::vector<std::jthread> threads;
        for (int w = 0; w < workers; ++w) {
            threads.emplace_back([&, w] {
                for (int i = w; i < kFramesPerIteration; i += workers) {
                    benchmark::DoNotOptimize(encoders[w]->encode(frame, {0.0, 1}).bytes.size());
                }
            });
        }
    }
    state.SetItemsProcessed(state.iterations() * kFramesPerIteration);
}
BENCHMARK(BM_WorkersThroughput)
    ->ArgNames({"workers", "rgb"})
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinWarmUpTime(bench_seconds(kWarmUpS))
    ->MinTime(bench_seconds(kMinTimeS));

/// The alternative the pool does not use: one encoder with a 2-thread parallel runner.
std::size_t encode_with_runner(JxlEncoder* enc, void* runner, const Frame& f) {
    JxlEncoderReset(enc);
    if (JxlEncoderSetParallelRunner(enc, JxlThreadParallelRunner, runner) != JXL_ENC_SUCCESS) {
        throw std::runtime_error("JxlEncoderSetParallelRunner failed");
    }
    JxlBasicInfo info;
    JxlEncoderInitBasicInfo(&info);
    info.xsize = f.width;
    info.ysize = f.height;
    info.bits_per_sample = 8;
    info.num_color_channels = static_cast<std::uint32_t>(channels(f.format));
    info.uses_original_profile = JXL_TRUE;
    info.orientation = JXL_ORIENT_ROTATE_90_CCW;
    JxlColorEncoding color;
    JxlColorEncodingSetToSRGB(&color, info.num_color_channels == 1 ? JXL_TRUE : JXL_FALSE);
    JxlEncoderFrameSettings* fs = JxlEncoderFrameSettingsCreate(enc, nullptr);
    const JxlPixelFormat format{info.num_color_channels, JXL_TYPE_UINT8, JXL_NATIVE_ENDIAN, 0};
    if (JxlEncoderSetBasicInfo(enc, &info) != JXL_ENC_SUCCESS ||
        JxlEncoderSetColorEncoding(enc, &color) != JXL_ENC_SUCCESS || fs == nullptr ||
        JxlEncoderFrameSettingsSetOption(fs, JXL_ENC_FRAME_SETTING_EFFORT, 1) != JXL_ENC_SUCCESS ||
        JxlEncoderSetFrameLossless(fs, JXL_TRUE) != JXL_ENC_SUCCESS ||
        JxlEncoderAddImageFrame(fs, &format, f.pixels.data(), f.pixels.size()) != JXL_ENC_SUCCESS) {
        throw std::runtime_error("libjxl set-up failed");
    }
    JxlEncoderCloseInput(enc);
    std::vector<std::uint8_t> out(f.pixels.size());
    std::uint8_t* next = out.data();
    std::size_t avail = out.size();
    // Lossless effort 1 of these scenes is far below the input size: one buffer suffices.
    if (JxlEncoderProcessOutput(enc, &next, &avail) != JXL_ENC_SUCCESS) {
        throw std::runtime_error(
            "JxlEncoderProcessOutput failed or needs more than the input size");
    }
    return out.size() - avail;
}

// Args: {format 0 = Mono8 | 1 = RGB8}
void BM_OneEncoderTwoThreads(benchmark::State& state) {
    const Frame frame =
        make_scene(state.range(0) == 0 ? PixelFormat::Mono8 : PixelFormat::RGB8, Rotation::Ccw90);
    std::unique_ptr<JxlEncoder, void (*)(JxlEncoder*)> enc(JxlEncoderCreate(nullptr),
                                                           JxlEncoderDestroy);
    std::unique_ptr<void, void (*)(void*)> runner(JxlThreadParallelRunnerCreate(nullptr, 2),
                                                  JxlThreadParallelRunnerDestroy);
    for (auto _ : state) {
        for (int i = 0; i < kFramesPerIteration; ++i) {
            benchmark::DoNotOptimize(encode_with_runner(enc.get(), runner.get(), frame));
        }
    }
    state.SetItemsProcessed(state.iterations() * kFramesPerIteration);
}
BENCHMARK(BM_OneEncoderTwoThreads)
    ->ArgNames({"rgb"})
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinWarmUpTime(bench_seconds(kWarmUpS))
    ->MinTime(bench_seconds(kMinTimeS));

// What storing the rotation as metadata saves: turning the pixels 90 degrees CCW in memory.
// Args: {format 0 = Mono8 | 1 = RGB8}
void BM_RotatePixelsCcw90(benchmark::State& state) {
    const Frame f =
        make_scene(state.range(0) == 0 ? PixelFormat::Mono8 : PixelFormat::RGB8, Rotation::None);
    const auto ch = static_cast<std::size_t>(channels(f.format));
    std::vector<std::uint8_t> out(f.pixels.size());
    for (auto _ : state) {
        for (std::uint32_t ys = 0; ys < f.height; ++ys) {
            for (std::uint32_t xs = 0; xs < f.width; ++xs) {
                // Source (xs, ys) lands at displayed (ys, width - 1 - xs), displayed width =
                // height.
                const std::size_t dst = (std::size_t{f.width - 1 - xs} * f.height + ys) * ch;
                const std::size_t src = (std::size_t{ys} * f.width + xs) * ch;
                for (std::size_t c = 0; c < ch; ++c)
                    out[dst + c] = f.pixels[src + c];
            }
        }
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_RotatePixelsCcw90)->ArgNames({"rgb"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fg

int main(int argc, char** argv) {
    const char* skip = std::getenv("FG_NO_MALLOC_TUNING");
    const bool tuned = !(skip != nullptr && skip[0] == '1') && fg::tune_malloc_for_large_frames();
    benchmark::AddCustomContext("malloc_tuning", tuned ? "on" : "off");
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
