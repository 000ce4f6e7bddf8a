#pragma once
// The sequence numbers of outbox messages, in order: what the journal tests compare.

#include <cstdint>
#include <vector>

#include "core/outbox.hpp"

namespace fg::test {

inline std::vector<std::uint64_t> seqs(const std::vector<OutboxMessage>& v) {
    std::vector<std::uint64_t> out;
    out.reserve(v.size());
    for (const auto& m : v)
        out.push_back(m.seq);
    return out;
}

}  // namespace fg::test
