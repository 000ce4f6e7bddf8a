#pragma once
// The two plain MQTT control topics of DESIGN.md 2.5 (docs/mqtt-api.md):
//
//   topic        payload                                   meaning
//   ControlCode  `0` | `1`                                 0 automatic sweep, 1 directed
//   TargetHDG    decimal degrees, digits[.digits], [0,360) heading to point at
//
// Surrounding ASCII whitespace (space, \t, \r, \n, \v, \f) is ignored. Rejected,
// with a ControlError saying why: more than kMaxControlPayload bytes, invalid
// UTF-8, a control character, empty, anything but the grammar above (signs,
// exponents, hex, NaN, inf, trailing junk), a heading outside [0, 360).
// Pure: the app turns a ControlError into a CommandAck / Status error.

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>

namespace fg {

inline constexpr std::size_t kMaxControlPayload = 64;

/// Names the topic, the payload (escaped, truncated) and what is allowed.
struct ControlError {
    std::string message;
};

/// ControlCode: 0 (automatic sweep) or 1 (directed: point at TargetHDG).
std::variant<int, ControlError> parse_control_code(std::string_view payload);

/// TargetHDG: heading in degrees, [0, 360).
std::variant<double, ControlError> parse_target_heading(std::string_view payload);

/// A payload made safe for a log line or an error: printable ASCII kept, `"` and
/// `\` escaped, every other byte as \xNN, cut after max_bytes input bytes ("...").
std::string escape_payload(std::string_view payload, std::size_t max_bytes = 32);

}  // namespace fg
