// libFuzzer target for the plain MQTT control topics: raw broker bytes ->
// parse_control_code and parse_target_heading (core/control_message.hpp).
//
// Invariants (any violation aborts, which libFuzzer reports as a crash):
// - an accepted ControlCode is 0 or 1; an accepted TargetHDG is finite and in [0, 360);
// - a refusal names its topic and is printable ASCII only (it reaches logs and
//   Status: no control byte or raw payload byte may pass through);
// - nothing over kMaxControlPayload bytes is accepted;
// - escape_payload's output is printable ASCII.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/control_message.hpp"
#include "fuzz_check.hpp"

namespace {

using fg::fuzz::check;

bool printable(std::string_view s) {
    for (const unsigned char c : s) {
        if (c < 0x20 || c > 0x7e) return false;
    }
    return true;
}

void check_refusal(const fg::ControlError& e, std::string_view topic, std::string_view payload) {
    check(e.message.starts_with(topic), "refusal does not name its topic", payload);
    check(printable(e.message), "refusal is not printable ASCII", payload);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view payload(reinterpret_cast<const char*>(data), size);
    const auto code = fg::parse_control_code(payload);
    if (const auto* e = std::get_if<fg::ControlError>(&code)) {
        check_refusal(*e, "ControlCode", payload);
    } else {
        const int c = std::get<int>(code);
        check(c == 0 || c == 1, "ControlCode other than 0 or 1", payload);
        check(size <= fg::kMaxControlPayload, "overlong ControlCode accepted", payload);
    }
    const auto heading = fg::parse_target_heading(payload);
    if (const auto* e = std::get_if<fg::ControlError>(&heading)) {
        check_refusal(*e, "TargetHDG", payload);
    } else {
        const double h = std::get<double>(heading);
        check(std::isfinite(h) && h >= 0.0 && h < 360.0, "heading outside [0, 360)", payload);
        check(size <= fg::kMaxControlPayload, "overlong TargetHDG accepted", payload);
    }
    check(printable(fg::escape_payload(payload)), "escape_payload let a byte through", payload);
    return 0;
}
