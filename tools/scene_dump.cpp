// scene_dump: writes one frame of the simulated scene (sim/scene_renderer.hpp)
// as a binary PPM to look at (docs/simulator-scene.md).
//
//   scene_dump OUT.ppm [HEADING_DEG [WIDTH HEIGHT]]
//
// HEADING_DEG defaults to the plume's bearing (123.4), the size to the
// default full sensor (2464x2056). Exit 0 on success, 64 for a bad argument,
// 1 when the frame cannot be rendered or written.

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scene_renderer.hpp"

namespace {

constexpr int kExUsage = 64;

double parse_number(const char* text, const char* what) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(v))
        throw std::invalid_argument(std::string(what) + " '" + text + "' is not a number");
    return v;
}

std::uint32_t parse_side(const char* text, const char* what) {
    const double v = parse_number(text, what);
    if (v < 1 || v > fg::kMaxSceneSide || v != std::floor(v))
        throw std::invalid_argument(std::string(what) + " '" + text +
                                    "': allowed a whole number 1.." +
                                    std::to_string(fg::kMaxSceneSide));
    return static_cast<std::uint32_t>(v);
}

}  // namespace

int main(int argc, char** argv) {
    const fg::SceneParams scene;  // the sim's defaults
    double heading = scene.smoke_bearing_deg;
    std::uint32_t width = 2464, height = 2056;
    try {
        if (argc != 2 && argc != 3 && argc != 5)
            throw std::invalid_argument("wrong argument count");
        if (argc >= 3) heading = parse_number(argv[2], "heading");
        if (argc == 5) {
            width = parse_side(argv[3], "width");
            height = parse_side(argv[4], "height");
        }
    } catch (const std::invalid_argument& e) {
        std::cerr << "scene_dump: " << e.what()
                  << "\nusage: scene_dump OUT.ppm [HEADING_DEG [WIDTH HEIGHT]]\n";
        return kExUsage;
    }
    std::vector<std::uint8_t> rgb;
    try {
        fg::render_scene(scene, heading, fg::PixelFormat::RGB8, width, height, rgb);
    } catch (const std::invalid_argument& e) {
        std::cerr << "scene_dump: " << e.what() << "\n";
        return 1;
    }
    std::ofstream out(argv[1], std::ios::binary);
    out << "P6\n" << width << " " << height << "\n255\n";
    out.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
    if (!out.good()) {
        std::cerr << "scene_dump: cannot write " << argv[1] << "\n";
        return 1;
    }
    return 0;
}
