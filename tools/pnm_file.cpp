#include "pnm_file.hpp"

#include <cctype>
#include <cstddef>

namespace fg {
namespace {

// Skips whitespace and '#' comments, then reads a decimal number; false if there is none.
bool next_number(const std::string& b, std::size_t& pos, std::uint64_t& value) {
    while (pos < b.size()) {
        if (b[pos] == '#') {
            while (pos < b.size() && b[pos] != '\n')
                ++pos;
        } else if (std::isspace(static_cast<unsigned char>(b[pos]))) {
            ++pos;
        } else {
            break;
        }
    }
    if (pos >= b.size() || !std::isdigit(static_cast<unsigned char>(b[pos]))) return false;
    value = 0;
    while (pos < b.size() && std::isdigit(static_cast<unsigned char>(b[pos]))) {
        value = value * 10 + static_cast<std::uint64_t>(b[pos++] - '0');
        if (value > 0xFFFFFFFFULL) return false;
    }
    return true;
}

}  // namespace

bool parse_pnm(const std::string& b, PnmImage& image, std::string& error) {
    if (b.size() < 2 || b[0] != 'P' || (b[1] != '5' && b[1] != '6')) {
        error = "not a binary PNM: it must start with P5 (grey) or P6 (RGB)";
        return false;
    }
    std::size_t pos = 2;
    std::uint64_t w = 0;
    std::uint64_t h = 0;
    std::uint64_t maxval = 0;
    if (!next_number(b, pos, w) || !next_number(b, pos, h) || !next_number(b, pos, maxval)) {
        error = "bad PNM header: width, height and maxval expected after the magic number";
        return false;
    }
    if (w == 0 || h == 0 || w > 65535 || h > 65535) {
        error = "size " + std::to_string(w) + "x" + std::to_string(h) +
                " is not supported: width and height must be 1 to 65535";
        return false;
    }
    if (maxval != 255) {
        error = "maxval " + std::to_string(maxval) + " is not supported: only 255 (8 bits)";
        return false;
    }
    if (pos >= b.size() || !std::isspace(static_cast<unsigned char>(b[pos]))) {
        error = "truncated: no raster after the header";
        return false;
    }
    ++pos;  // the single whitespace character before the raster
    image.channels = b[1] == '5' ? 1 : 3;
    image.width = static_cast<std::uint32_t>(w);
    image.height = static_cast<std::uint32_t>(h);
    const std::size_t need =
        static_cast<std::size_t>(w * h) * static_cast<std::size_t>(image.channels);
    const std::size_t have = b.size() - pos;
    if (have < need) {
        error = "truncated: the raster has " + std::to_string(have) + " of " +
                std::to_string(need) + " bytes";
        return false;
    }
    image.pixels.assign(b.begin() + static_cast<std::ptrdiff_t>(pos),
                        b.begin() + static_cast<std::ptrdiff_t>(pos + need));
    return true;
}

}  // namespace fg
