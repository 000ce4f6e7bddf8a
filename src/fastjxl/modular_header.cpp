#include "fastjxl/modular_header.hpp"

#include <cstdint>
#include <utility>
#include <vector>

#include "fastjxl/entropy_code.hpp"

namespace fg::fastjxl {
namespace {

// MA tree token contexts (ISO/IEC 18181-1 H.4.2).
constexpr unsigned kSplitValContext = 0;
constexpr unsigned kPropertyContext = 1;
constexpr unsigned kPredictorContext = 2;
constexpr unsigned kOffsetContext = 3;
constexpr unsigned kMultiplierLogContext = 4;
constexpr unsigned kMultiplierBitsContext = 5;
constexpr unsigned kNumTreeContexts = 6;

constexpr std::uint32_t kPredictorGradient = 5;  // clamped gradient
constexpr std::uint32_t kPropertyChannel = 0;

using Tokens = std::vector<std::pair<unsigned, std::uint32_t>>;  // (context, value)

void add_leaf(Tokens& t) {
    t.push_back({kPropertyContext, 0});  // leaf
    t.push_back({kPredictorContext, kPredictorGradient});
    t.push_back({kOffsetContext, 0});
    t.push_back({kMultiplierLogContext, 0});  // multiplier 1
    t.push_back({kMultiplierBitsContext, 0});
}

void add_split(Tokens& t, std::uint32_t property, std::uint32_t packed_splitval) {
    t.push_back({kPropertyContext, property + 1});
    t.push_back({kSplitValContext, packed_splitval});
}

}  // namespace

unsigned context_of_channel(unsigned c, unsigned channels) {
    if (channels == 1) return 0;
    // Leaves in decoding order: node 2 (channel <= 0), node 3 (> 1), node 4 (== 1).
    static constexpr unsigned kLeaf[3] = {0, 2, 1};
    return kLeaf[c];
}

void write_ma_tree(BitWriter& out, unsigned channels) {
    Tokens tokens;
    if (channels == 3) {
        add_split(tokens, kPropertyChannel, 0);  // node 0: channel > 0 ? node 1 : node 2
        add_split(tokens, kPropertyChannel, 2);  // node 1: channel > 1 ? node 3 : node 4
        add_leaf(tokens);                        // node 2: channel 0
        add_leaf(tokens);                        // node 3: channel 2
        add_leaf(tokens);                        // node 4: channel 1
    } else {
        add_leaf(tokens);
    }
    // All six tree contexts share one histogram; every value is below 16, its own token.
    const HybridUintConfig config{4, 0, 0};
    std::vector<std::vector<std::uint32_t>> counts(1, std::vector<std::uint32_t>(16, 0));
    for (const auto& [ctx, v] : tokens)
        ++counts[0][hybrid_encode(v, config).token];
    const EntropyCode code =
        build_entropy_code(counts, std::vector<std::uint8_t>(kNumTreeContexts, 0), {config});
    write_entropy_code(out, code);
    for (const auto& [ctx, v] : tokens)
        write_value(out, code, ctx, v);
}

void write_group_header(BitWriter& out, bool with_rct) {
    out.write(1, 1);  // use_global_tree
    out.write(1, 1);  // weighted predictor header all_default (unused by our predictor)
    if (!with_rct) {
        out.write(2, 0);  // no transforms
        return;
    }
    out.write(2, 1);  // one transform
    out.write(2, 0);  // kRCT
    out.write(2, 0);  // begin_c: U32 selector 0, u(3) ...
    out.write(3, 0);  // ... = 0
    out.write(2, 0);  // rct_type: U32 selector 0 = 6, YCoCg with no permutation
}

}  // namespace fg::fastjxl
