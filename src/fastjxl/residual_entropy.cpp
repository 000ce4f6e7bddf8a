#include "fastjxl/residual_entropy.hpp"

#include <cstddef>

#include "fastjxl/modular_header.hpp"

namespace fg::fastjxl {
namespace {

// 4-2-0: residuals below 16 are their own token; above, the token keeps two bits below
// the leading one (docs/fast-lossless.md has the measured alternatives).
constexpr HybridUintConfig kResidualConfig{4, 2, 0};
// Every copy uses distance symbol 1 ("the previous value"). Its histogram gets a second,
// unused symbol: libjxl 0.7 decodes a one-symbol prefix code as symbol 0 whatever symbol
// it names, and distance 0 means "the row above".
constexpr HybridUintConfig kDistanceConfig{0, 0, 0};
constexpr std::uint32_t kDistanceLast = 1;  // special distance 1: the previous value
constexpr std::size_t kAlphabet = kLz77MinSymbol + kLengthTokens;

std::uint32_t entry(const PrefixCode& pc, std::uint32_t symbol, std::uint32_t extra_bits,
                    std::uint32_t nbits) {
    if (symbol >= pc.lengths.size()) return 0;  // no code: never sent in this frame
    const std::uint32_t len = pc.lengths[symbol];
    return ((pc.codes[symbol] | (extra_bits << len)) << 5) | (len + nbits);
}

}  // namespace

EntropyCode ResidualTables::build(const std::vector<ContextCounts>& counts, unsigned channels,
                                  bool smooth) {
    std::vector<std::vector<std::uint32_t>> tokens(channels + 1,
                                                   std::vector<std::uint32_t>(kAlphabet, 0));
    for (unsigned c = 0; c < channels; ++c) {
        const unsigned ctx = context_of_channel(c, channels);
        auto& t = tokens[ctx];
        for (std::size_t v = 0; v < kMaxPacked; ++v) {
            t[hybrid_encode(static_cast<std::uint32_t>(v), kResidualConfig).token] +=
                counts[ctx].literals[v];
        }
        for (std::size_t l = 0; l < kLengthTokens; ++l)
            t[kLz77MinSymbol + l] += counts[ctx].lengths[l];
        if (!smooth) continue;
        // Sampled counts may miss rare values: give every reachable token a code.
        const std::uint32_t max_packed = (channels == 1 || c == 0) ? 510 : 1020;
        const std::uint32_t last = hybrid_encode(max_packed, kResidualConfig).token;
        for (std::uint32_t k = 0; k <= last; ++k)
            t[k] += 1;
        for (std::size_t l = 0; l < kLengthTokens; ++l)
            t[kLz77MinSymbol + l] += 1;
    }
    tokens[channels][kDistanceLast] = 1;  // every copy uses it; its count does not matter

    std::vector<std::uint8_t> map(channels + 1);
    for (unsigned h = 0; h <= channels; ++h)
        map[h] = static_cast<std::uint8_t>(h);
    std::vector<HybridUintConfig> configs(channels, kResidualConfig);
    configs.push_back(kDistanceConfig);
    EntropyCode code = build_entropy_code(tokens, map, configs);
    code.lz77 = true;

    literals_.assign(std::size_t{channels} * kMaxPacked, 0);
    lengths_.assign(std::size_t{channels} * kLengthTokens, 0);
    for (unsigned ctx = 0; ctx < channels; ++ctx) {
        const PrefixCode& pc = code.codes[ctx];
        for (std::size_t v = 0; v < kMaxPacked; ++v) {
            const HybridToken t = hybrid_encode(static_cast<std::uint32_t>(v), kResidualConfig);
            literals_[ctx * kMaxPacked + v] = entry(pc, t.token, t.bits, t.nbits);
        }
        for (std::size_t l = 0; l < kLengthTokens; ++l) {
            lengths_[ctx * kLengthTokens + l] =
                entry(pc, static_cast<std::uint32_t>(kLz77MinSymbol + l), 0, 0);
        }
    }
    distance_ = entry(code.codes[channels], kDistanceLast, 0, 0);
    return code;
}

ContextTables ResidualTables::context(unsigned ctx) const {
    return {literals_.data() + std::size_t{ctx} * kMaxPacked,
            lengths_.data() + std::size_t{ctx} * kLengthTokens, distance_};
}

}  // namespace fg::fastjxl
