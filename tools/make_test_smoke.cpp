// make_test_smoke: renders the simulated scene (sim/scene_renderer.hpp) looking
// straight at the smoke plume and writes it as JPEG XL: the bundled demo image
// assets/test_smoke.jxl that `firegimbal --demo` writes instead of encoding.
// scripts/make-test-smoke.sh builds this tool and regenerates the asset;
// docs/demo-and-display.md says why the parameters are what they are.
//
//   make_test_smoke OUT.jxl [--width 1280] [--height 1024] [--distance 1.0] [--effort 7]
//
// Deterministic: the scene is pure and libjxl is run single-threaded, so the
// same libjxl version gives the same bytes. Exit 0 on success, 64 for a bad
// argument, 1 when rendering, encoding or writing fails.

#include <sysexits.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "io/jxl_encoder.hpp"
#include "sim/scene_renderer.hpp"

namespace {

struct Args {
    std::string out;
    std::uint32_t width = 1280;  // the default camera size (docs/configuration.md)
    std::uint32_t height = 1024;
    fg::JxlSettings jxl{1.0, 7};  // visually lossless and small enough to commit
};

double number(const std::string& flag, const char* value) {
    char* end = nullptr;
    const double v = std::strtod(value, &end);
    if (end == value || *end != '\0') throw std::invalid_argument(flag + ": not a number");
    return v;
}

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--", 0) != 0) {
            if (!a.out.empty()) throw std::invalid_argument("more than one output path");
            a.out = arg;
            continue;
        }
        if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        const double v = number(arg, argv[++i]);
        if (arg == "--width") {
            a.width = static_cast<std::uint32_t>(v);
        } else if (arg == "--height") {
            a.height = static_cast<std::uint32_t>(v);
        } else if (arg == "--distance") {
            a.jxl.distance = v;
        } else if (arg == "--effort") {
            a.jxl.effort = static_cast<int>(v);
        } else {
            throw std::invalid_argument("unknown flag " + arg +
                                        " (allowed --width, --height, --distance, --effort)");
        }
    }
    if (a.out.empty()) throw std::invalid_argument("no output path");
    if (std::string err = fg::validate_jxl_settings(a.jxl); !err.empty()) {
        throw std::invalid_argument(err);
    }
    return a;
}

}  // namespace

int main(int argc, char** argv) {
    Args args;
    try {
        args = parse(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::cerr << "make_test_smoke: " << e.what()
                  << "\nusage: make_test_smoke OUT.jxl [--width W] [--height H] [--distance D] "
                     "[--effort E]\n";
        return EX_USAGE;
    }
    try {
        const fg::SceneParams scene;  // the sim's defaults: plume at 123.4 degrees, seed 1
        fg::Frame frame;
        frame.camera = "DEMO";
        frame.format = fg::PixelFormat::RGB8;
        frame.width = args.width;
        frame.height = args.height;
        frame.rotate = fg::Rotation::None;  // upright in any viewer
        fg::render_scene(scene, scene.smoke_bearing_deg, frame.format, frame.width, frame.height,
                         frame.pixels.bytes());
        fg::JxlFrameEncoder encoder;
        const fg::EncodeResult encoded = encoder.encode(frame, args.jxl);
        if (!encoded.ok()) throw std::runtime_error(encoded.error);
        std::ofstream out(args.out, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(encoded.bytes.data()),
                  static_cast<std::streamsize>(encoded.bytes.size()));
        out.close();
        if (!out) throw std::runtime_error("cannot write " + args.out);
        std::cout << args.out << ": " << frame.width << "x" << frame.height << " RGB8, "
                  << encoded.bytes.size() << " bytes\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "make_test_smoke: " << e.what() << "\n";
        return 1;
    }
}
