// fg-jxl-encode: encodes one binary PNM file with the daemon's own JPEG XL encoder code
// (io/jxl_encoder: fastjxl or libjxl) and prints one line: encoder, width, height, channels,
// bytes and the best time over the repeats. docs/fast-lossless.md.
//
// Exit status: 0 ok, 64 bad usage, 65 bad input file (EX_DATAERR), 66 input unreadable,
// 70 the encoder failed, 73 output not writable.

#include <sysexits.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "io/jxl_encoder.hpp"
#include "pnm_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: fg-jxl-encode IN.pgm|IN.ppm OUT.jxl [--encoder fast|libjxl] [--effort N]\n"
    "                     [--distance D] [--repeat N]\n";

struct Args {
    std::string in;
    std::string out;
    fg::JxlEncoderChoice encoder = fg::JxlEncoderChoice::Auto;
    int effort = 1;
    double distance = 0.0;
    int repeat = 1;
};

int usage_error(const std::string& what) {
    std::fprintf(stderr, "fg-jxl-encode: %s\n%s", what.c_str(), kUsage);
    return EX_USAGE;
}

bool parse_number(const std::string& text, double lo, double hi, double& value) {
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return !text.empty() && end != nullptr && *end == '\0' && value >= lo && value <= hi;
}

// Returns "" or what is wrong with the command line.
std::string parse_args(int argc, char** argv, Args& a) {
    std::vector<std::string> positional;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0) {
            positional.push_back(arg);
            continue;
        }
        if (i + 1 >= argc) return arg + " needs a value";
        const std::string v = argv[++i];
        double n = 0;
        if (arg == "--encoder") {
            if (v == "fast")
                a.encoder = fg::JxlEncoderChoice::Fast;
            else if (v == "libjxl")
                a.encoder = fg::JxlEncoderChoice::Libjxl;
            else
                return "--encoder " + v + ": allowed fast or libjxl";
        } else if (arg == "--effort") {
            if (!parse_number(v, 1, 9, n) || n != static_cast<int>(n))
                return "--effort " + v + ": allowed an integer 1 to 9";
            a.effort = static_cast<int>(n);
        } else if (arg == "--distance") {
            if (!parse_number(v, 0, 25, n)) return "--distance " + v + ": allowed 0 to 25";
            a.distance = n;
        } else if (arg == "--repeat") {
            if (!parse_number(v, 1, 100000, n) || n != static_cast<int>(n))
                return "--repeat " + v + ": allowed an integer 1 to 100000";
            a.repeat = static_cast<int>(n);
        } else {
            return "unknown option " + arg;
        }
    }
    if (positional.size() != 2) return "IN and OUT expected";
    a.in = positional[0];
    a.out = positional[1];
    if (a.encoder == fg::JxlEncoderChoice::Fast && (a.distance != 0.0 || a.effort != 1))
        return "--encoder fast is lossless with one speed: it needs --distance 0 and --effort 1";
    return {};
}

bool read_file(const std::string& path, std::string& bytes) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return false;
    bytes.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    return !f.bad();
}

}  // namespace

int main(int argc, char** argv) {
    Args a;
    if (std::string err = parse_args(argc, argv, a); !err.empty()) return usage_error(err);
    std::string bytes;
    if (!read_file(a.in, bytes)) {
        std::fprintf(stderr, "fg-jxl-encode: %s: cannot be read\n", a.in.c_str());
        return EX_NOINPUT;
    }
    fg::PnmImage pnm;
    std::string err;
    if (!fg::parse_pnm(bytes, pnm, err)) {
        std::fprintf(stderr, "fg-jxl-encode: %s: %s\n", a.in.c_str(), err.c_str());
        return EX_DATAERR;
    }
    fg::Frame frame;
    frame.camera = a.in;
    frame.format = pnm.channels == 1 ? fg::PixelFormat::Mono8 : fg::PixelFormat::RGB8;
    frame.width = pnm.width;
    frame.height = pnm.height;
    frame.pixels = std::move(pnm.pixels);
    frame.rotate = fg::Rotation::None;  // the file's own orientation
    const fg::JxlSettings settings{a.distance, a.effort,
                                   fg::resolve_jxl_encoder(a.encoder, a.distance, a.effort)};
    fg::JxlFrameEncoder encoder;
    fg::EncodeResult result;
    double best_ms = std::numeric_limits<double>::infinity();
    for (int i = 0; i < a.repeat; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        result = encoder.encode(frame, settings);
        const std::chrono::duration<double, std::milli> dt = std::chrono::steady_clock::now() - t0;
        if (!result.ok()) {
            std::fprintf(stderr, "fg-jxl-encode: %s: %s\n", a.in.c_str(), result.error.c_str());
            return EX_SOFTWARE;
        }
        if (dt.count() < best_ms) best_ms = dt.count();
    }
    std::ofstream out(a.out, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(result.bytes.data()),
              static_cast<std::streamsize>(result.bytes.size()));
    out.close();
    if (!out) {
        std::fprintf(stderr, "fg-jxl-encode: %s: cannot be written\n", a.out.c_str());
        return EX_CANTCREAT;
    }
    std::printf("encoder=%s width=%u height=%u channels=%d bytes=%zu best_ms=%.3f\n",
                fg::jxl_encoder_name(settings.encoder), frame.width, frame.height,
                fg::channels(frame.format), result.bytes.size(), best_ms);
    return 0;
}
