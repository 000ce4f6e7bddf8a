#include "tests/support/djxl.hpp"

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/support/process.hpp"

namespace fg::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

long next_number(std::istringstream& in) {
    in >> std::ws;
    while (in.peek() == '#') {
        std::string comment;
        std::getline(in, comment);
        in >> std::ws;
    }
    long v = -1;
    in >> v;
    return v;
}

}  // namespace

Pnm parse_pnm(const std::string& data) {
    std::istringstream in(data);
    std::string magic;
    in >> magic;
    if (magic != "P5" && magic != "P6") throw std::runtime_error("not P5/P6: " + magic);
    Pnm img;
    img.width = static_cast<std::uint32_t>(next_number(in));
    img.height = static_cast<std::uint32_t>(next_number(in));
    if (next_number(in) != 255) throw std::runtime_error("maxval is not 255");
    in.get();  // the single whitespace before the raster
    img.channels = magic == "P5" ? 1 : 3;
    const std::size_t n =
        std::size_t{img.width} * img.height * static_cast<std::size_t>(img.channels);
    img.pixels.resize(n);
    in.read(reinterpret_cast<char*>(img.pixels.data()), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n) throw std::runtime_error("short raster");
    return img;
}

Pnm djxl_decode(const fs::path& jxl, const fs::path& out_dir, int channels) {
    const fs::path out = out_dir / (jxl.stem().string() + (channels == 1 ? ".pgm" : ".ppm"));
    const fs::path log = out_dir / "djxl.log";
    auto proc = Process::spawn({"/usr/bin/djxl", jxl.string(), out.string()}, log);
    const auto rc = proc.wait_exit(60s);
    if (!rc || *rc != 0)
        throw std::runtime_error("djxl could not decode " + jxl.string() + ": " + read_file(log));
    return parse_pnm(read_file(out));
}

Pnm djxl_decode(const std::vector<std::uint8_t>& jxl, const fs::path& dir, int channels) {
    const fs::path in = dir / "in.jxl";
    std::ofstream out(in, std::ios::binary);
    out.write(reinterpret_cast<const char*>(jxl.data()), static_cast<std::streamsize>(jxl.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + in.string());
    return djxl_decode(in, dir, channels);
}

}  // namespace fg::test
