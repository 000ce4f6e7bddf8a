#pragma once
// Per-frame prefix codes for the residuals: one histogram per context (channel) over
// literal tokens and LZ77 length tokens, plus one for the LZ77 distance, and the lookup
// tables the hot loop writes with.

#include <cstdint>
#include <vector>

#include "fastjxl/entropy_code.hpp"
#include "fastjxl/residual_coder.hpp"

namespace fg::fastjxl {

class ResidualTables {
  public:
    /// Builds the codes from `counts` (one per context). `smooth` gives every token a
    /// sample could have missed a code (needed when the counts come from sampled rows).
    EntropyCode build(const std::vector<ContextCounts>& counts, unsigned channels, bool smooth);

    /// Tables for context `ctx`; valid until the next build().
    ContextTables context(unsigned ctx) const;

  private:
    std::vector<std::uint32_t> literals_;
    std::vector<std::uint32_t> lengths_;
    std::uint32_t distance_ = 0;
};

}  // namespace fg::fastjxl
