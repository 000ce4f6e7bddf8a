#pragma once
// Pure value parsers and checks behind the config key table (core/config_keys.hpp).
// Each returns std::nullopt (or an error text) instead of throwing, so the
// parser can prefix the one message with the file, line, section and key.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fg::config {

/// A numeric interval; lo_open/hi_open make "(0, 720]" or "[0, 360)".
struct Range {
    double lo = 0.0;
    double hi = 0.0;
    bool lo_open = false;
    bool hi_open = false;

    bool contains(double v) const;
    std::string text() const;  ///< "[0, 100]", "(0, 720]"
};

/// A whole decimal integer ("12", "-3"); anything else (space, "1.5", "0x1") fails.
std::optional<long long> parse_integer(std::string_view s);

/// A whole finite decimal number ("0.2", "1e3"); NaN, infinity and junk fail.
std::optional<double> parse_number(std::string_view s);

/// true/false/1/0/yes/no/on/off, case-insensitive.
std::optional<bool> parse_bool(std::string_view s);

/// Shortest text that reads back as v: "10", "0.2", "123.4".
std::string format_number(double v);

/// Items separated by commas and/or whitespace; empty items are skipped.
std::vector<std::string> split_list(std::string_view s);

/// Why `uri` is not scheme://host:port (tcp, ssl, ws, wss, mqtt, mqtts), or nullopt.
std::optional<std::string> uri_problem(std::string_view uri);

/// [A-Za-z0-9_-]{1,max_len}: tower and camera names become topic and path segments.
bool is_name(std::string_view s, std::size_t max_len);

/// Levenshtein distance, ASCII case-insensitive: "Capture" is 0 from "capture".
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is within distance 2, else nullopt.
std::optional<std::string> closest(std::string_view word,
                                   const std::vector<std::string>& candidates);

/// ASCII case-insensitive equality.
bool iequals(std::string_view a, std::string_view b);

}  // namespace fg::config
