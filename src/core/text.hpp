#pragma once
// Small text helpers shared by every parser (config, control topics, console,
// simulator). Bytes, not <cctype>: no locale, and bytes >= 0x80 are plain data.

#include <string_view>

namespace fg {

/// The six ASCII blanks: space, \t, \r, \n, \v, \f.
constexpr bool is_ascii_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// `s` without leading and trailing ASCII blanks.
constexpr std::string_view trim(std::string_view s) {
    while (!s.empty() && is_ascii_space(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && is_ascii_space(s.back()))
        s.remove_suffix(1);
    return s;
}

}  // namespace fg
