#pragma once
// The one way a fuzz target reports a broken invariant: print what and the
// input, then abort so libFuzzer keeps the crashing input.

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace fg::fuzz {

inline void check(bool ok, const char* what, std::string_view payload) {
    if (ok) return;
    std::fprintf(stderr, "invariant broken: %s\npayload: '%.*s'\n", what,
                 static_cast<int>(payload.size()), payload.data());
    std::abort();
}

}  // namespace fg::fuzz
