#pragma once
// Small text helpers shared by every parser (config, control topics, console,
// simulator). Bytes, not <cctype>: no locale, and bytes >= 0x80 are plain data.

#include <algorithm>
#include <string_view>
#include <vector>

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

/// The words of `text`: the runs between any of the `separators` (empty runs dropped).
inline std::vector<std::string_view> split_words(std::string_view text,
                                                 std::string_view separators) {
    std::vector<std::string_view> words;
    std::size_t at = 0;
    while (at < text.size()) {
        at = text.find_first_not_of(separators, at);
        if (at == std::string_view::npos) break;
        const std::size_t end = std::min(text.find_first_of(separators, at), text.size());
        words.push_back(text.substr(at, end - at));
        at = end;
    }
    return words;
}

}  // namespace fg
