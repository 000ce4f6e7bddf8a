#pragma once
// Binary PNM input for fg-jxl-encode: P5 (grey) and P6 (RGB) with maxval 255, the two
// frame layouts the daemon encodes (Mono8, RGB8).

#include <cstdint>
#include <string>
#include <vector>

namespace fg {

struct PnmImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    int channels = 0;  ///< 1 (P5) or 3 (P6)
    std::vector<std::uint8_t> pixels;
};

/// Parses the bytes of a PNM file. On failure returns false and sets `error` to what is wrong
/// ("not a binary PNM ...", "maxval 65535 ...", "truncated ...").
bool parse_pnm(const std::string& bytes, PnmImage& image, std::string& error);

}  // namespace fg
