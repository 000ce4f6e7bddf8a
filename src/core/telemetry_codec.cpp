#include "core/telemetry_codec.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace fg {
namespace {

enum class Kind { Literal, Integer, Flag, Degrees, Decimal };

struct FieldSpec {
    const char* name;
    Kind kind;
    std::int64_t min = 0;  ///< Integer: the range the firmware can produce (the header's table)
    std::int64_t max = 0;
};

constexpr std::int64_t kInt32Min = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t kInt32Max = std::numeric_limits<std::int32_t>::max();

// Index i is wire field i + 1.
constexpr std::array<FieldSpec, kTelemetryFields> kFields{{
    {"$", Kind::Literal},
    {"Xenc", Kind::Integer, kInt32Min, kInt32Max},
    {"Xerr", Kind::Integer, kInt32Min, kInt32Max},
    {"sgt_val", Kind::Integer, -65535, 65535},
    {"sgt_stat", Kind::Flag},
    {"is_moving", Kind::Flag},
    {"control_status", Kind::Integer, -32768, 32767},
    {"hdg", Kind::Degrees},
    {"deviation_warn", Kind::Flag},
    {"humid", Kind::Decimal},
    {"temp", Kind::Decimal},
    {"fan_pwm", Kind::Integer, 0, 1000000},
}};

// Quotes outside text for a log line: non-printable bytes as \xNN, long text cut.
std::string quoted(std::string_view text) {
    constexpr std::size_t kMaxShown = 40;
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out = "'";
    for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 0xf];
        }
    }
    if (text.size() > kMaxShown) out += "...";
    return out + "'";
}

TelemetryRejection reject(TelemetryFault fault, std::size_t index, std::string_view text,
                          std::string_view what) {
    const std::string name = kFields[index].name;
    std::string msg = "field " + std::to_string(index + 1) + " (" + name + ") = " + quoted(text) +
                      ": " + std::string(what);
    return {fault, name, std::move(msg)};
}

std::string int_allowed(std::size_t index) {
    return "allowed a decimal integer in [" + std::to_string(kFields[index].min) + ", " +
           std::to_string(kFields[index].max) + "]";
}

// True when the text is a whole from_chars decimal that is NaN or infinite ("nan", "-inf").
bool is_non_finite_text(std::string_view text) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    return ec == std::errc{} && end == text.data() + text.size() && !std::isfinite(v);
}

// Any int64 first, then the field's own range (flags check theirs in parse_flag).
std::optional<TelemetryRejection> parse_int64(std::string_view text, std::size_t index,
                                              std::int64_t& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    const bool whole = end == text.data() + text.size();
    if (ec == std::errc::result_out_of_range && whole) {
        return reject(TelemetryFault::OutOfRange, index, text,
                      "out of range, " + int_allowed(index));
    }
    if (ec == std::errc{} && whole && !text.empty()) return std::nullopt;
    if (is_non_finite_text(text)) {
        return reject(TelemetryFault::NotFinite, index, text, "not finite, " + int_allowed(index));
    }
    return reject(TelemetryFault::NotANumber, index, text, "not an integer, " + int_allowed(index));
}

std::optional<TelemetryRejection> parse_integer(std::string_view text, std::size_t index,
                                                std::int64_t& out) {
    if (auto bad = parse_int64(text, index, out)) return bad;
    if (out < kFields[index].min || out > kFields[index].max) {
        return reject(TelemetryFault::OutOfRange, index, text,
                      "out of range, " + int_allowed(index));
    }
    return std::nullopt;
}

std::optional<TelemetryRejection> parse_flag(std::string_view text, std::size_t index, int& out) {
    std::int64_t v = 0;
    if (auto bad = parse_int64(text, index, v)) {
        const char* what = bad->fault == TelemetryFault::NotFinite    ? "not finite"
                           : bad->fault == TelemetryFault::OutOfRange ? "out of range"
                                                                      : "not an integer";
        return reject(bad->fault, index, text, std::string(what) + ", allowed 0 or 1");
    }
    if (v != 0 && v != 1) {
        return reject(TelemetryFault::OutOfRange, index, text, "out of range, allowed 0 or 1");
    }
    out = static_cast<int>(v);
    return std::nullopt;
}

std::optional<TelemetryRejection> parse_decimal(std::string_view text, std::size_t index,
                                                double& out) {
    const bool degrees = kFields[index].kind == Kind::Degrees;
    const std::string allowed =
        degrees ? "allowed [0, 360]" : "allowed a finite decimal number, e.g. 21.50";
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    if (end != text.data() + text.size() || text.empty() ||
        (ec != std::errc{} && ec != std::errc::result_out_of_range)) {
        return reject(TelemetryFault::NotANumber, index, text, "not a number, " + allowed);
    }
    if (ec == std::errc::result_out_of_range) {
        return reject(TelemetryFault::OutOfRange, index, text,
                      "beyond the range of a double, " + allowed);
    }
    if (!std::isfinite(out)) {
        return reject(TelemetryFault::NotFinite, index, text, "not finite, " + allowed);
    }
    if (degrees && !(out >= 0.0 && out <= 360.0)) {
        return reject(TelemetryFault::OutOfRange, index, text, "out of range, " + allowed);
    }
    out += 0.0;  // -0.0 becomes 0.0, so it formats as "0.00"
    return std::nullopt;
}

// Splits into exactly kTelemetryFields views, or returns the number of fields found.
std::size_t split_fields(std::string_view line,
                         std::array<std::string_view, kTelemetryFields>& fields) {
    std::size_t count = 0;
    std::size_t start = 0;
    while (true) {
        const std::size_t sep = line.find(';', start);
        if (count < kTelemetryFields) fields[count] = line.substr(start, sep - start);
        ++count;
        if (sep == std::string_view::npos) return count;
        start = sep + 1;
    }
}

std::optional<TelemetryRejection> parse_fields(
    const std::array<std::string_view, kTelemetryFields>& f, MotorTelemetry& t) {
    std::optional<TelemetryRejection> bad;
    // Wire order; the first bad field is the one reported.
    (bad = parse_integer(f[1], 1, t.Xenc)) || (bad = parse_integer(f[2], 2, t.Xerr)) ||
        (bad = parse_integer(f[3], 3, t.sgt_val)) || (bad = parse_flag(f[4], 4, t.sgt_stat)) ||
        (bad = parse_flag(f[5], 5, t.is_moving)) ||
        (bad = parse_integer(f[6], 6, t.control_status)) || (bad = parse_decimal(f[7], 7, t.hdg)) ||
        (bad = parse_flag(f[8], 8, t.deviation_warn)) || (bad = parse_decimal(f[9], 9, t.humid)) ||
        (bad = parse_decimal(f[10], 10, t.temp)) || (bad = parse_integer(f[11], 11, t.fan_pwm));
    return bad;
}

void append_fixed2(std::string& out, double v) {
    // Fixed notation of DBL_MAX needs 309 digits + ".00".
    std::array<char, 320> buf{};
    const auto [end, ec] =
        std::to_chars(buf.data(), buf.data() + buf.size(), v + 0.0, std::chars_format::fixed, 2);
    // The buffer fits every double (inf/nan print as words the parser rejects).
    std::string_view text(buf.data(), ec == std::errc{} ? end - buf.data() : 0);
    if (text == "-0.00") text.remove_prefix(1);  // a tiny negative rounds to plain zero
    out += text;
}

}  // namespace

TelemetryParse parse_telemetry(std::string_view line) {
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.size() > kMaxTelemetryLine) {
        return TelemetryRejection{TelemetryFault::TooLong, "line",
                                  "line is " + std::to_string(line.size()) +
                                      " bytes long, allowed at most " +
                                      std::to_string(kMaxTelemetryLine)};
    }
    std::array<std::string_view, kTelemetryFields> fields;
    const std::size_t count = split_fields(line, fields);
    if (count != kTelemetryFields) {
        return TelemetryRejection{TelemetryFault::FieldCount, "line",
                                  "line " + quoted(line) + " has " + std::to_string(count) +
                                      " ';'-separated fields, allowed exactly 12"};
    }
    if (fields[0] != "$") {
        return reject(TelemetryFault::NoDollar, 0, fields[0], "allowed exactly '$'");
    }
    MotorTelemetry t;
    if (auto bad = parse_fields(fields, t)) return std::move(*bad);
    return t;
}

std::string format_telemetry(const MotorTelemetry& t) {
    std::string out = "$";
    const auto add_int = [&out](std::int64_t v) { out += ';' + std::to_string(v); };
    const auto add_dec = [&out](double v) {
        out += ';';
        append_fixed2(out, v);
    };
    add_int(t.Xenc);
    add_int(t.Xerr);
    add_int(t.sgt_val);
    add_int(t.sgt_stat);
    add_int(t.is_moving);
    add_int(t.control_status);
    add_dec(t.hdg);
    add_int(t.deviation_warn);
    add_dec(t.humid);
    add_dec(t.temp);
    add_int(t.fan_pwm);
    return out;
}

const char* to_string(TelemetryFault f) {
    switch (f) {
        case TelemetryFault::FieldCount:
            return "field_count";
        case TelemetryFault::NoDollar:
            return "no_dollar";
        case TelemetryFault::NotANumber:
            return "not_a_number";
        case TelemetryFault::OutOfRange:
            return "out_of_range";
        case TelemetryFault::NotFinite:
            return "not_finite";
        case TelemetryFault::TooLong:
            return "too_long";
    }
    return "unknown";
}

}  // namespace fg
