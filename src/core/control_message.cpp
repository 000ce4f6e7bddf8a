#include "core/control_message.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/text.hpp"

namespace fg {
namespace {

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// Length of the UTF-8 sequence starting at s[i], or 0 when it is malformed
// (overlong forms, surrogates and code points above U+10FFFF included).
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (b0 < 0x80) return 1;
    std::size_t len = 0;
    unsigned lo = 0x80;
    unsigned hi = 0xBF;  // allowed range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        len = 2;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
        len = 3;
        if (b0 == 0xE0) lo = 0xA0;
        if (b0 == 0xED) hi = 0x9F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        len = 4;
        if (b0 == 0xF0) lo = 0x90;
        if (b0 == 0xF4) hi = 0x8F;
    } else {
        return 0;
    }
    if (i + len > s.size()) return 0;
    for (std::size_t k = 1; k < len; ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        const unsigned min = k == 1 ? lo : 0x80;
        const unsigned max = k == 1 ? hi : 0xBF;
        if (b < min || b > max) return 0;
    }
    return len;
}

bool valid_utf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8_sequence_length(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

bool has_control_char(std::string_view s) {
    for (char c : s) {
        const auto b = static_cast<unsigned char>(c);
        if (b < 0x20 || b == 0x7F) return true;
    }
    return false;
}

ControlError error(const char* topic, std::string_view payload, const std::string& why,
                   const char* allowed) {
    return ControlError{std::string(topic) + ": payload \"" + escape_payload(payload) + "\" " +
                        why + "; allowed: " + allowed};
}

// The checks both topics share; returns the trimmed payload or an error.
std::variant<std::string_view, ControlError> checked(const char* topic, std::string_view payload,
                                                     const char* allowed) {
    if (payload.size() > kMaxControlPayload) {
        return error(topic, payload,
                     "is too long (" + std::to_string(payload.size()) + " bytes, at most " +
                         std::to_string(kMaxControlPayload) + ")",
                     allowed);
    }
    if (!valid_utf8(payload)) return error(topic, payload, "is not valid UTF-8", allowed);
    const std::string_view body = trim(payload);
    if (body.empty()) return error(topic, payload, "is empty", allowed);
    if (has_control_char(body)) {
        return error(topic, payload, "contains a control character", allowed);
    }
    return body;
}

// digits[.digits]: no sign, exponent, hex, inf or nan.
bool plain_decimal(std::string_view s) {
    std::size_t i = 0;
    while (i < s.size() && is_digit(s[i]))
        ++i;
    if (i == 0) return false;
    if (i == s.size()) return true;
    if (s[i] != '.') return false;
    const std::size_t frac = ++i;
    while (i < s.size() && is_digit(s[i]))
        ++i;
    return i > frac && i == s.size();
}

}  // namespace

std::string escape_payload(std::string_view payload, std::size_t max_bytes) {
    std::string out;
    const std::size_t n = std::min(payload.size(), max_bytes);
    for (std::size_t i = 0; i < n; ++i) {
        const auto b = static_cast<unsigned char>(payload[i]);
        if (b == '"' || b == '\\') {
            out += '\\';
            out += static_cast<char>(b);
        } else if (b >= 0x20 && b < 0x7F) {
            out += static_cast<char>(b);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", b);
            out += buf;
        }
    }
    if (payload.size() > n) out += "...";
    return out;
}

std::variant<int, ControlError> parse_control_code(std::string_view payload) {
    static constexpr const char* kAllowed =
        "0 (automatic sweep) or 1 (directed, point at TargetHDG)";
    auto body = checked("ControlCode", payload, kAllowed);
    if (auto* e = std::get_if<ControlError>(&body)) return std::move(*e);
    const std::string_view s = std::get<std::string_view>(body);
    if (s == "0") return 0;
    if (s == "1") return 1;
    return error("ControlCode", payload, "is not a control code", kAllowed);
}

std::variant<double, ControlError> parse_target_heading(std::string_view payload) {
    static constexpr const char* kAllowed =
        "a heading in degrees, decimal, in [0, 360), e.g. 123.4";
    auto body = checked("TargetHDG", payload, kAllowed);
    if (auto* e = std::get_if<ControlError>(&body)) return std::move(*e);
    const std::string_view s = std::get<std::string_view>(body);
    if (!plain_decimal(s)) return error("TargetHDG", payload, "is not a decimal number", kAllowed);
    double value = 0.0;
    const auto [end, ec] =
        std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::fixed);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
        return error("TargetHDG", payload, "is not a decimal number", kAllowed);
    }
    if (value >= 360.0) return error("TargetHDG", payload, "is out of range", kAllowed);
    return value;
}

}  // namespace fg
