#pragma once
// Test support: decoding JPEG XL with the real decoder, `djxl` (Debian's
// libjxl-tools), which applies the stored orientation, into a binary PNM that
// the test reads back. Failures throw std::runtime_error with djxl's log, so a
// test fails naming what went wrong.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fg::test {

struct Pnm {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    int channels = 0;                  ///< 1 (P5, grey) or 3 (P6, RGB)
    std::vector<std::uint8_t> pixels;  ///< 8-bit samples, rows top to bottom, RGB interleaved
};

/// Parses a binary PGM (P5) or PPM (P6) with maxval 255, as djxl writes them.
Pnm parse_pnm(const std::string& data);

/// Decodes the file `jxl` to out_dir/<stem>.pgm (channels 1) or .ppm (3).
Pnm djxl_decode(const std::filesystem::path& jxl, const std::filesystem::path& out_dir,
                int channels);
/// Writes `jxl` to dir/in.jxl and decodes it.
Pnm djxl_decode(const std::vector<std::uint8_t>& jxl, const std::filesystem::path& dir,
                int channels);

}  // namespace fg::test
