#include "fastjxl/entropy_code.hpp"

#include <algorithm>
#include <cstddef>

namespace fg::fastjxl {
namespace {

constexpr unsigned kPrefixMaxBits = 15;  // JPEG XL's limit on prefix code lengths

unsigned ceil_log2(std::size_t n) {
    unsigned bits = 0;
    while ((std::size_t{1} << bits) < n)
        ++bits;
    return bits;
}

unsigned floor_log2(std::uint32_t v) {
    return 31U - static_cast<unsigned>(__builtin_clz(v));
}

void write_context_map(BitWriter& out, const std::vector<std::uint8_t>& map) {
    const std::uint8_t largest = *std::max_element(map.begin(), map.end());
    const unsigned bits = ceil_log2(std::size_t{largest} + 1);  // <= 3 for our maps
    out.write(1, 1);                                            // simple context map
    out.write(2, bits);
    for (auto h : map)
        out.write(bits, h);
}

void write_uint_config(BitWriter& out, const HybridUintConfig& c, unsigned log_alpha_size) {
    // log_alpha_size is 15 for prefix codes, 8 for LZ77 lengths.
    out.write(ceil_log2(log_alpha_size + 1), c.split_exponent);
    if (c.split_exponent == log_alpha_size) return;
    out.write(ceil_log2(c.split_exponent + 1), c.msb_in_token);
    out.write(ceil_log2(c.split_exponent - c.msb_in_token + 1), c.lsb_in_token);
}

// DecodeVarLenUint16: alphabet size - 1 as "0" or "1, n (4 bits), n bits".
void write_alphabet_size(BitWriter& out, std::size_t size) {
    const auto v = static_cast<std::uint32_t>(size - 1);
    if (v == 0) {
        out.write(1, 0);
        return;
    }
    const unsigned n = floor_log2(v);
    out.write(1, 1);
    out.write(4, n);
    out.write(n, v - (1U << n));
}

}  // namespace

HybridToken hybrid_encode(std::uint32_t value, const HybridUintConfig& c) {
    const std::uint32_t split = 1U << c.split_exponent;
    if (value < split) return {value, 0, 0};
    const unsigned n = floor_log2(value);
    const std::uint32_t m = value - (1U << n);
    HybridToken t;
    t.token = split + ((n - c.split_exponent) << (c.msb_in_token + c.lsb_in_token)) +
              ((m >> (n - c.msb_in_token)) << c.lsb_in_token) + (m & ((1U << c.lsb_in_token) - 1));
    t.nbits = n - c.msb_in_token - c.lsb_in_token;
    t.bits = (value >> c.lsb_in_token) & ((1U << t.nbits) - 1);
    return t;
}

EntropyCode build_entropy_code(const std::vector<std::vector<std::uint32_t>>& token_counts,
                               const std::vector<std::uint8_t>& context_map,
                               const std::vector<HybridUintConfig>& configs) {
    EntropyCode code{false, context_map, configs, {}};
    for (std::size_t h = 0; h < token_counts.size(); ++h) {
        const auto& counts = token_counts[h];
        std::size_t alphabet = 1;
        for (std::size_t t = 0; t < counts.size(); ++t) {
            if (counts[t] != 0) alphabet = t + 1;
        }
        std::vector<std::uint32_t> trimmed(counts.begin(),
                                           counts.begin() + static_cast<std::ptrdiff_t>(alphabet));
        // libjxl 0.7 decodes a one-symbol prefix code as symbol 0 whatever symbol it names
        // (seen with a 1x1 frame of value 200): give a lone non-zero token a partner.
        const auto used =
            std::count_if(trimmed.begin(), trimmed.end(), [](std::uint32_t n) { return n != 0; });
        if (used == 1 && alphabet > 1) trimmed[0] += 1;
        code.codes.push_back(build_prefix_code(trimmed, kPrefixMaxBits));
    }
    return code;
}

void write_entropy_code(BitWriter& out, const EntropyCode& code) {
    out.write(1, code.lz77 ? 1 : 0);
    if (code.lz77) {
        out.write(2, 0);                                       // min_symbol 224
        out.write(2, 2);                                       // min_length 5 + u(2) ...
        out.write(2, 2);                                       // ... = 7
        write_uint_config(out, HybridUintConfig{4, 0, 0}, 8);  // copy lengths
    }
    if (code.context_map.size() > 1) write_context_map(out, code.context_map);
    out.write(1, 1);  // prefix codes, not ANS
    for (const auto& c : code.configs)
        write_uint_config(out, c, kPrefixMaxBits);
    for (const auto& pc : code.codes)
        write_alphabet_size(out, pc.lengths.size());
    for (const auto& pc : code.codes) {
        if (pc.lengths.size() > 1) write_prefix_code(out, pc);
    }
}

void write_value(BitWriter& out, const EntropyCode& code, unsigned ctx, std::uint32_t value) {
    const unsigned h = code.context_map[ctx];
    const HybridToken t = hybrid_encode(value, code.configs[h]);
    const PrefixCode& pc = code.codes[h];
    out.write(pc.lengths[t.token], pc.codes[t.token]);
    out.write(t.nbits, t.bits);
}

}  // namespace fg::fastjxl
