// libFuzzer target for the serial input path: bytes -> LineSplitter -> parse_telemetry.
//
// Invariants (any violation aborts, which libFuzzer reports as a crash):
// - splitting is independent of how the bytes are chunked into feeds;
// - a line is never empty, never holds '\n' and is never longer than the splitter's limit;
// - an accepted line has hdg in [0, 360], flags 0/1, finite decimals and every integer in
//   its wire-format range;
// - format(parse(x)) parses again (unless huge decimals make it TooLong) to the same integers
//   and the decimals rounded to 0.01, and that value is a fixed point of format -> parse.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/line_splitter.hpp"
#include "core/telemetry_codec.hpp"

namespace {

constexpr std::size_t kMaxLine = 512;

void check(bool ok, const char* what, std::string_view line) {
    if (ok) return;
    std::fprintf(stderr, "invariant broken: %s\nline: '%.*s'\n", what,
                 static_cast<int>(line.size()), line.data());
    std::abort();
}

// Equal after format's rounding to 2 decimals (plus the double's own rounding).
bool near_2dp(double a, double b) {
    return std::fabs(a - b) <= 0.005 + std::fabs(a) * 4.5e-16;
}

void check_round_trip(const fg::MotorTelemetry& t, std::string_view line) {
    const std::string text = fg::format_telemetry(t);
    const auto again = fg::parse_telemetry(text);
    if (text.size() > fg::kMaxTelemetryLine) {
        const auto* r = std::get_if<fg::TelemetryRejection>(&again);
        check(r != nullptr && r->fault == fg::TelemetryFault::TooLong, "long format not TooLong",
              line);
        return;
    }
    const auto* t2 = std::get_if<fg::MotorTelemetry>(&again);
    check(t2 != nullptr, "format(parse(x)) was rejected", line);
    check(t2->Xenc == t.Xenc && t2->Xerr == t.Xerr && t2->sgt_val == t.sgt_val &&
              t2->sgt_stat == t.sgt_stat && t2->is_moving == t.is_moving &&
              t2->control_status == t.control_status && t2->deviation_warn == t.deviation_warn &&
              t2->fan_pwm == t.fan_pwm,
          "integers changed in the round trip", line);
    check(near_2dp(t.hdg, t2->hdg) && near_2dp(t.humid, t2->humid) && near_2dp(t.temp, t2->temp),
          "decimals moved more than 0.005 in the round trip", line);
    const auto third = fg::parse_telemetry(fg::format_telemetry(*t2));
    const auto* t3 = std::get_if<fg::MotorTelemetry>(&third);
    check(t3 != nullptr && *t3 == *t2, "format -> parse is not a fixed point", line);
}

void check_line(std::string_view line) {
    const auto parsed = fg::parse_telemetry(line);
    if (const auto* r = std::get_if<fg::TelemetryRejection>(&parsed)) {
        check(!r->message.empty() && !r->field.empty(), "rejection without field or message", line);
        return;
    }
    const auto& t = std::get<fg::MotorTelemetry>(parsed);
    check(t.hdg >= 0.0 && t.hdg <= 360.0, "hdg outside [0, 360]", line);
    const auto is_flag = [](int v) { return v == 0 || v == 1; };
    check(is_flag(t.sgt_stat) && is_flag(t.is_moving) && is_flag(t.deviation_warn),
          "flag other than 0/1", line);
    check(std::isfinite(t.hdg) && std::isfinite(t.humid) && std::isfinite(t.temp),
          "non-finite value accepted", line);
    // The header's ranges: Xerr and Xenc fit an int32, so no |Xerr| can overflow.
    const auto within = [](std::int64_t v, std::int64_t lo, std::int64_t hi) {
        return v >= lo && v <= hi;
    };
    check(within(t.Xenc, INT32_MIN, INT32_MAX) && within(t.Xerr, INT32_MIN, INT32_MAX) &&
              within(t.sgt_val, -65535, 65535) && within(t.control_status, -32768, 32767) &&
              within(t.fan_pwm, 0, 1000000),
          "integer outside its wire-format range accepted", line);
    check(line.size() <= fg::kMaxTelemetryLine + 1, "overlong line accepted", line);
    check_round_trip(t, line);
}

// Feeds the same bytes in chunks whose sizes come from the bytes themselves.
std::vector<std::string> feed_chunked(fg::LineSplitter& s, std::string_view bytes) {
    std::vector<std::string> out;
    std::size_t step = 1;
    while (!bytes.empty()) {
        const std::size_t n = std::min(bytes.size(), step);
        for (auto& l : s.feed(bytes.substr(0, n)))
            out.push_back(std::move(l));
        step = 1 + static_cast<unsigned char>(bytes[0]) % 37;
        bytes.remove_prefix(n);
    }
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    fg::LineSplitter whole(kMaxLine);
    fg::LineSplitter chunked(kMaxLine);
    const auto lines = whole.feed(bytes);
    check(feed_chunked(chunked, bytes) == lines, "chunked feeds split differently", bytes);
    check(whole.overlong_dropped() == chunked.overlong_dropped(), "overlong counts differ", bytes);
    check(whole.pending_bytes() <= kMaxLine + 1, "splitter buffer above its bound", bytes);
    for (const auto& line : lines) {
        check(!line.empty() && line.size() <= kMaxLine, "bad line length from splitter", line);
        check(line.find('\n') == std::string::npos, "newline inside a line", line);
        check_line(line);
    }
    check_line(bytes);  // the raw input as one line, newlines and all
    return 0;
}
