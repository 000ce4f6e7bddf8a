#pragma once
// Telemetry line codec of the motor controller (DESIGN.md 2.3, docs/serial-protocol.md).
//
// Wire format: one line, `;`-separated, exactly 12 fields, terminated by "\n" or "\r\n":
//
//   $;<Xenc>;<Xerr>;<sgt_val>;<sgt_stat>;<is_moving>;<control_status>;<hdg>;<deviation_warn>;
//     <humid>;<temp>;<fan_pwm>
//
// | #  | field          | type    | unit              | allowed                            |
// |----|----------------|---------|-------------------|------------------------------------|
// |  1 | $              | literal | -                 | exactly `$`                        |
// |  2 | Xenc           | integer | encoder counts    | int32 [-2147483648, 2147483647]    |
// |  3 | Xerr           | integer | encoder counts    | int32 [-2147483648, 2147483647]    |
// |  4 | sgt_val        | integer | StallGuard value  | [-65535, 65535]                    |
// |  5 | sgt_stat       | flag    | 1 = stall         | 0 or 1                             |
// |  6 | is_moving      | flag    | see [motion]      | 0 or 1                             |
// |  7 | control_status | integer | controller code   | [-32768, 32767]                    |
// |  8 | hdg            | decimal | degrees           | [0, 360], finite                   |
// |  9 | deviation_warn | flag    | 1 = deviation     | 0 or 1                             |
// | 10 | humid          | decimal | relative humid. % | finite                             |
// | 11 | temp           | decimal | degrees Celsius   | finite                             |
// | 12 | fan_pwm        | integer | controller units  | [0, 1000000]                       |
//
// The integer ranges are what the firmware can produce (32-bit encoder registers, a
// 10-bit StallGuard reading, small status codes, a PWM duty up to the largest
// [health] fan_max_pwm), with room to spare; anything beyond is garbage (wrong baud,
// line noise) and is rejected, so no later arithmetic (|Xerr|) can overflow.
//
// Numbers must parse WHOLE with std::from_chars: an optional '-', digits (decimals may have a
// fraction and an exponent); no '+', no spaces, no hex, no trailing text ("12abc" is rejected).
// A line longer than kMaxTelemetryLine bytes (not counting a trailing '\r') is rejected.
// Rejected lines are dropped and counted by the caller; the previous telemetry stays current.
//
// Pure: no I/O, no clock, no logging. Thread-safe (no shared state).

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>

#include "core/telemetry.hpp"

namespace fg {

/// Longest accepted telemetry line in bytes, without its terminator.
inline constexpr std::size_t kMaxTelemetryLine = 256;
/// Number of `;`-separated fields in a telemetry line.
inline constexpr std::size_t kTelemetryFields = 12;

enum class TelemetryFault { FieldCount, NoDollar, NotANumber, OutOfRange, NotFinite, TooLong };

/// Why a line was dropped.
struct TelemetryRejection {
    TelemetryFault fault;
    std::string field;    ///< protocol name ("hdg", "$"), or "line" for FieldCount/TooLong
    std::string message;  ///< e.g. "field 8 (hdg) = '361.5': out of range, allowed [0, 360]"
};

using TelemetryParse = std::variant<MotorTelemetry, TelemetryRejection>;

/// Parses one line without its terminator (a trailing '\r' is tolerated).
TelemetryParse parse_telemetry(std::string_view line);

/// The line the controller sends, without the newline; hdg/humid/temp with 2 decimals.
/// parse_telemetry(format_telemetry(t)) gives t back with the decimals rounded to 0.01
/// (a humid/temp beyond about 1e100 makes a line the parser rejects as TooLong).
std::string format_telemetry(const MotorTelemetry& t);

/// Short name of a fault for logs and counters: "field_count", "not_a_number", ...
const char* to_string(TelemetryFault f);

}  // namespace fg
