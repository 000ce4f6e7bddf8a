#include "fastjxl/fast_lossless_encoder.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <thread>

#include "fastjxl/codestream_header.hpp"
#include "fastjxl/entropy_code.hpp"
#include "fastjxl/modular_header.hpp"
#include "fastjxl/residual_coder.hpp"
#include "fastjxl/residual_entropy.hpp"

namespace fg::fastjxl {
namespace {

constexpr std::size_t kGroupDim = 256;
constexpr std::size_t kLfGroupDim = kGroupDim * 8;
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 28;  // codestream level 5
// Frames this large sample every 8th row for the histograms (docs/fast-lossless.md).
constexpr std::uint64_t kSampleFromPixels = std::uint64_t{1} << 20;
constexpr std::size_t kSampleRowStep = 8;

std::size_t ceil_div(std::size_t a, std::size_t b) {
    return (a + b - 1) / b;
}

// Runs fn(task, worker) for tasks [0, n) on `threads` threads, contiguous ranges each.
template <typename Fn>
void run_tasks(std::size_t n, unsigned threads, const Fn& fn) {
    if (threads <= 1 || n <= 1) {
        for (std::size_t t = 0; t < n; ++t)
            fn(t, 0U);
        return;
    }
    const unsigned workers = static_cast<unsigned>(std::min<std::size_t>(threads, n));
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) {
        pool.emplace_back([&, w] {
            const std::size_t begin = n * w / workers;
            const std::size_t end = n * (w + 1) / workers;
            for (std::size_t t = begin; t < end; ++t)
                fn(t, w);
        });
    }
    for (auto& th : pool)
        th.join();
}

// YCoCg-R: the lifting steps that RCT type 6 undoes exactly.
__attribute__((always_inline)) inline void forward_rct_body(const std::uint8_t* rgb,
                                                            std::size_t pixels, std::int16_t* y,
                                                            std::int16_t* co, std::int16_t* cg) {
    for (std::size_t i = 0; i < pixels; ++i) {
        const auto r = static_cast<std::int16_t>(rgb[3 * i]);
        const auto g = static_cast<std::int16_t>(rgb[3 * i + 1]);
        const auto b = static_cast<std::int16_t>(rgb[3 * i + 2]);
        const auto o = static_cast<std::int16_t>(r - b);
        const auto tmp = static_cast<std::int16_t>(b + (o >> 1));
        const auto c = static_cast<std::int16_t>(g - tmp);
        y[i] = static_cast<std::int16_t>(tmp + (c >> 1));
        co[i] = o;
        cg[i] = c;
    }
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void forward_rct_avx2(const std::uint8_t* rgb, std::size_t pixels,
                                                      std::int16_t* y, std::int16_t* co,
                                                      std::int16_t* cg) {
    forward_rct_body(rgb, pixels, y, co, cg);
}
#endif

void forward_rct(const std::uint8_t* rgb, std::size_t pixels, std::int16_t* y, std::int16_t* co,
                 std::int16_t* cg) {
#if defined(__x86_64__)
    if (simd_in_use()) {
        forward_rct_avx2(rgb, pixels, y, co, cg);
        return;
    }
#endif
    forward_rct_body(rgb, pixels, y, co, cg);
}

}  // namespace

struct FastLosslessEncoder::Frame {
    std::size_t width = 0;
    std::size_t height = 0;
    unsigned channels = 1;
    std::size_t xgroups = 0;
    std::size_t num_groups = 0;
    std::size_t num_lf_groups = 0;
    std::size_t row_step = 1;
    Plane<std::uint8_t> grey;
    std::array<Plane<std::int16_t>, 3> ycocg;

    Rect group(std::size_t g) const {
        const std::size_t x0 = (g % xgroups) * kGroupDim;
        const std::size_t y0 = (g / xgroups) * kGroupDim;
        return {x0, y0, std::min(kGroupDim, width - x0), std::min(kGroupDim, height - y0)};
    }
    bool single_group() const { return num_groups == 1; }
};

std::string validate_image(const ImageView& image, std::size_t pixel_bytes) {
    if (image.channels != 1 && image.channels != 3) {
        return "fastjxl: " + std::to_string(image.channels) +
               " channels: only 1 (grey) or 3 (RGB) allowed";
    }
    if (image.width == 0 || image.height == 0) {
        return "fastjxl: size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
               ": width and height must be at least 1";
    }
    const std::uint64_t pixels = std::uint64_t{image.width} * image.height;
    if (pixels > kMaxPixels) {
        return "fastjxl: " + std::to_string(pixels) + " pixels: at most " +
               std::to_string(kMaxPixels) + " allowed";
    }
    if (image.orientation < 1 || image.orientation > 8) {
        return "fastjxl: orientation " + std::to_string(image.orientation) + ": allowed 1 to 8";
    }
    const std::uint64_t need = pixels * image.channels;
    if (image.pixels == nullptr || pixel_bytes != need) {
        return "fastjxl: " + std::to_string(pixel_bytes) + " pixel bytes for " +
               std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
               std::to_string(image.channels) + ": exactly " + std::to_string(need) + " needed";
    }
    return {};
}

void FastLosslessEncoder::count_all(const Frame& f, unsigned threads) {
    const unsigned workers = std::max(1U, threads);
    counts_.assign(std::size_t{workers} * f.channels, ContextCounts{});
    run_tasks(f.num_groups, threads, [&](std::size_t g, unsigned w) {
        const Rect r = f.group(g);
        for (unsigned c = 0; c < f.channels; ++c) {
            ContextCounts& counts =
                counts_[std::size_t{w} * f.channels + context_of_channel(c, f.channels)];
            if (f.channels == 1) {
                count_residuals(f.grey, r, f.row_step, counts);
            } else {
                count_residuals(f.ycocg[c], r, f.row_step, counts);
            }
        }
    });
    for (unsigned w = 1; w < workers; ++w) {
        for (unsigned ctx = 0; ctx < f.channels; ++ctx) {
            const ContextCounts& from = counts_[std::size_t{w} * f.channels + ctx];
            ContextCounts& to = counts_[ctx];
            for (std::size_t i = 0; i < kMaxPacked; ++i)
                to.literals[i] += from.literals[i];
            for (std::size_t i = 0; i < kLengthTokens; ++i)
                to.lengths[i] += from.lengths[i];
        }
    }
    counts_.resize(f.channels);
}

void FastLosslessEncoder::write_groups(const Frame& f, unsigned threads) {
    if (group_bits_.size() < f.num_groups) group_bits_.resize(f.num_groups);
    run_tasks(f.num_groups, threads, [&](std::size_t g, unsigned) {
        BitWriter& out = group_bits_[g];
        out.clear();
        const Rect r = f.group(g);
        // The worst case up front (24 bits a sample): no regrowth copies mid-group.
        out.reserve(r.width * r.height * f.channels * 3 + 64);
        if (!f.single_group()) write_group_header(out, false);
        for (unsigned c = 0; c < f.channels; ++c) {
            const ContextTables t = tables_.context(context_of_channel(c, f.channels));
            if (f.channels == 1) {
                write_residuals(f.grey, r, t, out);
            } else {
                write_residuals(f.ycocg[c], r, t, out);
            }
        }
        out.pad_to_byte();
    });
}

// The frame's geometry, and for RGB the colour-transformed planes.
FastLosslessEncoder::Frame FastLosslessEncoder::plan_frame(const ImageView& image) {
    Frame f;
    f.width = image.width;
    f.height = image.height;
    f.channels = image.channels;
    f.xgroups = ceil_div(f.width, kGroupDim);
    f.num_groups = f.xgroups * ceil_div(f.height, kGroupDim);
    f.num_lf_groups = ceil_div(f.width, kLfGroupDim) * ceil_div(f.height, kLfGroupDim);
    const std::size_t pixels = f.width * f.height;
    f.row_step = pixels >= kSampleFromPixels ? kSampleRowStep : 1;
    if (f.channels == 1) {
        f.grey = {image.pixels, f.width};
    } else {
        ycocg_.resize(3 * pixels);
        std::int16_t* p = ycocg_.data();
        forward_rct(image.pixels, pixels, p, p + pixels, p + 2 * pixels);
        for (unsigned c = 0; c < 3; ++c)
            f.ycocg[c] = {p + c * pixels, f.width};
    }
    return f;
}

// LfGlobal: no LF dequantisation, the global MA tree and histograms, the global
// header; `sections` gets every TOC entry.
BitWriter FastLosslessEncoder::lf_global(const Frame& f, const EntropyCode& code,
                                         std::vector<std::uint32_t>& sections) const {
    BitWriter global;
    global.write(1, 1);  // LfChannelDequantization all_default
    global.write(1, 1);  // a global tree follows
    write_ma_tree(global, f.channels);
    write_entropy_code(global, code);
    write_group_header(global, f.channels == 3);
    if (f.single_group()) {
        // Everything in one section: the group's samples belong to the global stream.
        const BitWriter& g = group_bits_[0];
        global.reserve(g.byte_size() + 8);
        for (std::size_t i = 0; i < g.byte_size(); ++i)
            global.put(8, g.data()[i]);
        global.pad_to_byte();
        sections.push_back(static_cast<std::uint32_t>(global.byte_size()));
        return global;
    }
    global.pad_to_byte();
    sections.push_back(static_cast<std::uint32_t>(global.byte_size()));
    sections.insert(sections.end(), f.num_lf_groups + 1, 0);  // LF groups, HfGlobal: empty
    for (std::size_t g = 0; g < f.num_groups; ++g)
        sections.push_back(static_cast<std::uint32_t>(group_bits_[g].byte_size()));
    return global;
}

// Headers, TOC and LfGlobal, then the groups in TOC order, into `out`.
void FastLosslessEncoder::assemble(const ImageView& image, const Frame& f, const BitWriter& global,
                                   const std::vector<std::uint32_t>& sections,
                                   std::vector<std::uint8_t>& out) {
    header_.clear();
    write_image_header(header_, image.width, image.height, image.channels, image.orientation);
    write_frame_header(header_);
    write_toc(header_, sections);
    header_.append_bytes(global.data(), global.byte_size());
    const bool groups_follow = !f.single_group();
    std::size_t total = header_.byte_size();
    if (groups_follow) {
        for (std::size_t g = 0; g < f.num_groups; ++g)
            total += group_bits_[g].byte_size();
    }
    out.resize(total);
    std::memcpy(out.data(), header_.data(), header_.byte_size());
    if (!groups_follow) return;
    std::size_t pos = header_.byte_size();
    for (std::size_t g = 0; g < f.num_groups; ++g) {
        std::memcpy(out.data() + pos, group_bits_[g].data(), group_bits_[g].byte_size());
        pos += group_bits_[g].byte_size();
    }
}

std::string FastLosslessEncoder::encode(const ImageView& image, std::size_t pixel_bytes,
                                        const EncoderOptions& options,
                                        std::vector<std::uint8_t>& out) {
    if (std::string err = validate_image(image, pixel_bytes); !err.empty()) return err;
    const Frame f = plan_frame(image);
    const unsigned threads = std::max(1U, options.threads);
    count_all(f, threads);
    const EntropyCode code = tables_.build(counts_, f.channels, f.row_step > 1);
    write_groups(f, threads);
    std::vector<std::uint32_t> sections;
    const BitWriter global = lf_global(f, code, sections);
    assemble(image, f, global, sections, out);
    return {};
}

}  // namespace fg::fastjxl
