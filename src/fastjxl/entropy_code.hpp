#pragma once
// A set of prefix-coded histograms as JPEG XL signals them before an entropy-coded stream
// (ISO/IEC 18181-1 annex C: LZ77 off, context map, prefix codes, hybrid-uint configs).
//
// Values become (token, extra bits) with a hybrid-uint configuration: small values are
// their own token, larger ones send their top bits in the token and the rest raw.

#include <cstdint>
#include <vector>

#include "fastjxl/bit_writer.hpp"
#include "fastjxl/prefix_code.hpp"

namespace fg::fastjxl {

struct HybridUintConfig {
    unsigned split_exponent = 4;
    unsigned msb_in_token = 2;
    unsigned lsb_in_token = 0;
};

struct HybridToken {
    std::uint32_t token = 0;
    std::uint32_t nbits = 0;
    std::uint32_t bits = 0;
};

HybridToken hybrid_encode(std::uint32_t value, const HybridUintConfig& config);

/// One prefix code per histogram, with contexts mapped to histograms by `context_map`.
struct EntropyCode {
    /// LZ77 on: tokens from 224 are copy lengths (4-0-0, at least 7); the last context of
    /// context_map is then the distance context.
    bool lz77 = false;
    std::vector<std::uint8_t> context_map;  ///< one entry per context
    std::vector<HybridUintConfig> configs;  ///< one per histogram
    std::vector<PrefixCode> codes;          ///< one per histogram; lengths.size() = alphabet
};

/// Builds the code for token counts (one vector per histogram). Trailing unused tokens are
/// dropped from the alphabet; every histogram keeps at least one symbol. A histogram with
/// one used token other than 0 gets a second one (see build_entropy_code).
EntropyCode build_entropy_code(const std::vector<std::vector<std::uint32_t>>& token_counts,
                               const std::vector<std::uint8_t>& context_map,
                               const std::vector<HybridUintConfig>& configs);

/// Writes the histogram header that DecodeHistograms reads (prefix codes, no LZ77).
void write_entropy_code(BitWriter& out, const EntropyCode& code);

/// Writes one value in context `ctx` (slow path: headers and the MA tree).
void write_value(BitWriter& out, const EntropyCode& code, unsigned ctx, std::uint32_t value);

}  // namespace fg::fastjxl
