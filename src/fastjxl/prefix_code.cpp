#include "fastjxl/prefix_code.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

namespace fg::fastjxl {
namespace {

// Order in which the code-length code's own lengths are sent (RFC 7932 3.5).
constexpr std::array<std::uint8_t, 18> kCodeLengthOrder = {1, 2, 3, 4,  0,  5,  17, 6,  16,
                                                           7, 8, 9, 10, 11, 12, 13, 14, 15};
// Fixed code for a code-length code length 0..5: {bits, nbits}, already LSB-first.
constexpr std::array<std::array<std::uint8_t, 2>, 6> kStaticLengthCode = {
    {{0, 2}, {7, 4}, {3, 3}, {2, 2}, {1, 2}, {15, 4}}};

// Plain Huffman lengths, no limit; O(n^2) is fine for alphabets of at most ~64 symbols.
std::vector<std::uint8_t> huffman_lengths(const std::vector<std::uint32_t>& counts) {
    struct Node {
        std::uint64_t weight;
        int left;
        int right;
    };
    std::vector<Node> nodes;
    std::vector<int> live;
    for (std::size_t s = 0; s < counts.size(); ++s) {
        if (counts[s] == 0) continue;
        live.push_back(static_cast<int>(nodes.size()));
        nodes.push_back({counts[s], -1, static_cast<int>(s)});
    }
    std::vector<std::uint8_t> lengths(counts.size(), 0);
    if (live.size() < 2) return lengths;
    while (live.size() > 1) {
        // Pick the two lightest live nodes.
        std::sort(live.begin(), live.end(), [&](int a, int b) {
            return nodes[a].weight != nodes[b].weight ? nodes[a].weight > nodes[b].weight : a > b;
        });
        const int a = live.back();
        live.pop_back();
        const int b = live.back();
        live.pop_back();
        live.push_back(static_cast<int>(nodes.size()));
        nodes.push_back({nodes[a].weight + nodes[b].weight, a, b});
    }
    // Depth of every leaf: walk down from the root.
    std::vector<std::pair<int, int>> stack = {{live[0], 0}};
    while (!stack.empty()) {
        auto [n, depth] = stack.back();
        stack.pop_back();
        if (nodes[n].left < 0) {
            lengths[nodes[n].right] = static_cast<std::uint8_t>(std::max(depth, 1));
        } else {
            stack.push_back({nodes[n].left, depth + 1});
            stack.push_back({nodes[n].right, depth + 1});
        }
    }
    return lengths;
}

std::vector<std::uint16_t> canonical_codes(const std::vector<std::uint8_t>& lengths) {
    std::array<std::uint16_t, 17> count{};
    for (auto len : lengths)
        ++count[len];
    count[0] = 0;
    std::array<std::uint16_t, 17> next{};
    std::uint16_t code = 0;
    for (int len = 1; len <= 16; ++len) {
        code = static_cast<std::uint16_t>((code + count[len - 1]) << 1);
        next[len] = code;
    }
    std::vector<std::uint16_t> codes(lengths.size(), 0);
    for (std::size_t s = 0; s < lengths.size(); ++s) {
        const unsigned len = lengths[s];
        if (len == 0) continue;
        const unsigned c = next[len]++;
        unsigned rev = 0;  // the decoder reads the code's most significant bit first
        for (unsigned i = 0; i < len; ++i)
            rev |= ((c >> i) & 1U) << (len - 1 - i);
        codes[s] = static_cast<std::uint16_t>(rev);
    }
    return codes;
}

void write_simple_code(BitWriter& out, std::size_t alphabet_size, std::size_t symbol) {
    unsigned max_bits = 0;  // bits per symbol: enough for alphabet_size - 1
    while ((std::size_t{1} << max_bits) < alphabet_size)
        ++max_bits;
    out.write(2, 1);  // simple code
    out.write(2, 0);  // one symbol
    out.write(max_bits, symbol);
}

}  // namespace

PrefixCode build_prefix_code(const std::vector<std::uint32_t>& counts, unsigned max_length) {
    std::vector<std::uint32_t> c = counts;
    PrefixCode code;
    while (true) {
        code.lengths = huffman_lengths(c);
        const unsigned longest = *std::max_element(code.lengths.begin(), code.lengths.end());
        if (longest <= max_length) break;
        // Flatten the distribution until the tree is shallow enough; rare in practice.
        for (auto& n : c)
            n = n == 0 ? 0 : (n >> 1) | 1U;
    }
    code.codes = canonical_codes(code.lengths);
    return code;
}

void write_prefix_code(BitWriter& out, const PrefixCode& code) {
    const std::vector<std::uint8_t>& lengths = code.lengths;
    std::size_t used = 0;
    std::size_t last = 0;
    for (std::size_t s = 0; s < lengths.size(); ++s) {
        if (lengths[s] == 0) continue;
        ++used;
        last = s;
    }
    if (used < 2) {
        // Zero or one used symbol: a one-symbol simple code, decoded with zero bits.
        write_simple_code(out, lengths.size(), used == 0 ? 0 : last);
        return;
    }
    // Code-length code over the literal lengths 0..15 (no run-length symbols 16/17).
    std::vector<std::uint32_t> cl_counts(18, 0);
    for (std::size_t s = 0; s <= last; ++s)
        ++cl_counts[lengths[s]];
    int distinct = 0;
    for (auto n : cl_counts)
        distinct += n > 0 ? 1 : 0;
    // A one-symbol code-length code would make the decoder read all 18 entries; a dummy
    // second symbol keeps the signalled code complete and is never sent.
    if (distinct == 1) ++cl_counts[lengths[last] == 1 ? 2 : 1];
    const PrefixCode cl = build_prefix_code(cl_counts, 5);

    out.write(2, 0);  // complex code, no skipped code-length lengths
    std::size_t last_sent = 0;
    for (std::size_t i = 0; i < kCodeLengthOrder.size(); ++i) {
        if (cl.lengths[kCodeLengthOrder[i]] != 0) last_sent = i;
    }
    for (std::size_t i = 0; i <= last_sent; ++i) {
        const auto& sc = kStaticLengthCode[cl.lengths[kCodeLengthOrder[i]]];
        out.write(sc[1], sc[0]);
    }
    // The decoder stops once the code is complete, i.e. right after the last used symbol.
    for (std::size_t s = 0; s <= last; ++s)
        out.write(cl.lengths[lengths[s]], cl.codes[lengths[s]]);
}

}  // namespace fg::fastjxl
