#pragma once
// Prefix (Huffman) codes as JPEG XL signals them: the Brotli format (RFC 7932 3.4/3.5),
// read by libjxl's HuffmanDecodingData. Codes are canonical, so the lengths say it all.

#include <cstdint>
#include <vector>

#include "fastjxl/bit_writer.hpp"

namespace fg::fastjxl {

/// A prefix code over symbols [0, lengths.size()); length 0 = symbol unused.
struct PrefixCode {
    std::vector<std::uint8_t> lengths;
    std::vector<std::uint16_t> codes;  ///< bit-reversed, ready for LSB-first put()
};

/// Length-limited Huffman code for `counts` (at most `max_length` bits per symbol). With a
/// single used symbol its length is 0: JPEG XL then spends no bits on it at all.
PrefixCode build_prefix_code(const std::vector<std::uint32_t>& counts, unsigned max_length);

/// Writes `code` for an alphabet of lengths.size() symbols (which must be >= 2: an alphabet
/// of one symbol is signalled by its size alone). Uses the simple form for one used symbol.
void write_prefix_code(BitWriter& out, const PrefixCode& code);

}  // namespace fg::fastjxl
