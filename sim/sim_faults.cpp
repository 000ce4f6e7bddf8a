#include "sim/sim_faults.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "core/text.hpp"

namespace fg {
namespace {

std::optional<bool> on_off(std::string_view v) {
    if (v == "on" || v == "1") return true;
    if (v == "off" || v == "0") return false;
    return std::nullopt;
}

template <typename T>
std::optional<T> number(std::string_view v) {
    T x{};
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
    if (ec != std::errc{} || end != v.data() + v.size()) return std::nullopt;
    return x;
}

constexpr const char* kAllowed =
    "allowed: stall on|off, deviation on|off, xerr N, silence on|off, garble on|off, temp "
    "C|off, unplug on|off, flood on|off, clear";

}  // namespace

std::string garbled_line(std::uint64_t seed) {
    std::string line(kGarbledLineBytes, '\0');
    std::uint64_t x = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    for (char& c : line) {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        const auto b = static_cast<unsigned char>(x >> 56);
        c = static_cast<char>(b == '\n' ? '~' : b);  // a '\n' would end the line early
    }
    return line + "\r\n";
}

std::optional<std::string> apply_fault_line(std::string_view raw, SimFaults& f) {
    const std::string_view line = trim(raw);
    const auto space = line.find(' ');
    const std::string_view word = line.substr(0, space);
    const std::string_view arg =
        space == std::string_view::npos ? "" : trim(line.substr(space + 1));
    const std::string bad = "sim control '" + std::string(line) + "' not understood; ";
    if (word == "clear" && arg.empty()) {
        f = SimFaults{};
        return std::nullopt;
    }
    if (word == "stall" || word == "deviation" || word == "silence" || word == "garble" ||
        word == "unplug" || word == "flood") {
        const auto v = on_off(arg);
        if (!v) return bad + kAllowed;
        (word == "stall"       ? f.stall
         : word == "deviation" ? f.deviation
         : word == "silence"   ? f.silent
         : word == "garble"    ? f.garbled
         : word == "unplug"    ? f.unplugged
                               : f.flood) = *v;
        return std::nullopt;
    }
    if (word == "xerr") {
        const auto n = number<std::int64_t>(arg);
        if (!n) return bad + kAllowed;
        f.xerr_offset = *n;
        return std::nullopt;
    }
    if (word == "temp") {
        if (arg == "off") {
            f.temp_c.reset();
            return std::nullopt;
        }
        const auto c = number<double>(arg);
        if (!c || !std::isfinite(*c)) return bad + kAllowed;
        f.temp_c = *c;
        return std::nullopt;
    }
    return bad + kAllowed;
}

}  // namespace fg
