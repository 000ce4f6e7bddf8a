#include "core/config_values.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>

namespace fg::config {

namespace {

char lower(char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

constexpr std::array<std::string_view, 6> kUriSchemes = {"tcp", "ssl",  "ws",
                                                         "wss", "mqtt", "mqtts"};

// Splits "host:port" or "[v6]:port"; returns the problem or nullopt.
std::optional<std::string> host_port_problem(std::string_view hp) {
    std::size_t colon;
    if (hp.starts_with('[')) {
        auto close = hp.find(']');
        if (close == std::string_view::npos || close == 1) return "IPv6 host must be [address]";
        colon = close + 1;
        if (colon >= hp.size() || hp[colon] != ':') return "needs a port: host:PORT";
    } else {
        colon = hp.rfind(':');
        if (colon == std::string_view::npos) return "needs a port: host:PORT";
        if (colon == 0) return "needs a host before the port";
        if (hp.substr(0, colon).find(':') != std::string_view::npos)
            return "IPv6 host must be in brackets: [address]:PORT";
    }
    auto port = parse_integer(hp.substr(colon + 1));
    if (!port || *port < 1 || *port > 65535) return "port must be an integer in [1, 65535]";
    return std::nullopt;
}

}  // namespace

bool Range::contains(double v) const {
    bool above = lo_open ? v > lo : v >= lo;
    bool below = hi_open ? v < hi : v <= hi;
    return above && below;
}

std::string Range::text() const {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
}

std::optional<long long> parse_integer(std::string_view s) {
    long long v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::optional<double> parse_number(std::string_view s) {
    double v = 0.0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

std::optional<bool> parse_bool(std::string_view s) {
    for (auto t : {"true", "1", "yes", "on"})
        if (iequals(s, t)) return true;
    for (auto f : {"false", "0", "no", "off"})
        if (iequals(s, f)) return false;
    return std::nullopt;
}

std::string format_number(double v) {
    std::array<char, 32> buf{};
    // fixed: integral bounds read "1000000", not "1e+06".
    auto [end, ec] =
        std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed);
    return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

std::vector<std::string> split_list(std::string_view s) {
    std::vector<std::string> out;
    std::string item;
    for (char c : s) {
        if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
            if (!item.empty()) out.push_back(std::move(item));
            item.clear();
        } else {
            item += c;
        }
    }
    if (!item.empty()) out.push_back(std::move(item));
    return out;
}

std::optional<std::string> uri_problem(std::string_view uri) {
    auto sep = uri.find("://");
    auto scheme = uri.substr(0, sep == std::string_view::npos ? 0 : sep);
    if (sep == std::string_view::npos ||
        std::find(kUriSchemes.begin(), kUriSchemes.end(), scheme) == kUriSchemes.end())
        return "scheme must be tcp://, ssl://, ws://, wss://, mqtt:// or mqtts://";
    auto rest = uri.substr(sep + 3);
    auto slash = rest.find('/');
    if (slash != std::string_view::npos && scheme != "ws" && scheme != "wss")
        return "only ws:// and wss:// URIs may have a path";
    return host_port_problem(rest.substr(0, slash));
}

bool is_name(std::string_view s, std::size_t max_len) {
    if (s.empty() || s.size() > max_len) return false;
    return std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t up = row[j];
            std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
            diag = up;
        }
    }
    return row[b.size()];
}

std::optional<std::string> closest(std::string_view word,
                                   const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t best_d = 3;  // suggestions further than 2 edits away are noise
    for (const auto& c : candidates) {
        auto d = edit_distance(word, c);
        if (d < best_d) {
            best_d = d;
            best = c;
        }
    }
    return best;
}

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                              [](char x, char y) { return lower(x) == lower(y); });
}

}  // namespace fg::config
