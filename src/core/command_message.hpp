#pragma once
// The JSON `Command` topic and its `CommandAck` (DESIGN.md 2.5, docs/mqtt-api.md).
//
//   Command in   {"cmd":"point","heading":123.4,"id":"a1"}   point at a heading
//                {"cmd":"sweep"}  {"cmd":"pause"}  {"cmd":"capture"}  {"cmd":"init"}
//                {"cmd":"sweep","id":"a2","ts":1766000000000}   sent at ts (Unix ms)
//   CommandAck   {"id":"a1","ok":true}
//                {"id":"a1","ok":false,"error":"..."}
//                {"id":"a3","ok":true,"files":["RGB/1766000000123.jxl"],"next":null}  (files)
//
// `id` is optional (null is the same as absent): a string of 1 to
// kMaxCommandIdBytes bytes or an integer, echoed unchanged in the ack (null
// when absent or itself invalid). `ts` is optional too (null is the same as
// absent): when the station sent it, Unix milliseconds; the daemon refuses a
// Command older than [mqtt] command_max_age_s (core/command_guard.hpp). The
// commands and their fields come from the one table in core/operator_command.hpp.
//
// Strict: a payload is refused, with a message naming what was wrong and what
// is allowed, when it is over kMaxCommandPayload bytes, empty, not valid UTF-8
// or holds a NUL byte,
// not JSON (NaN and Infinity are not JSON), not an object, has a duplicate
// field, a field that its cmd does not take (typos must not be ignored), no
// `cmd`, an unknown `cmd`, or a field of the wrong type. The heading's range
// is checked where every command source meets: Daemon::execute.
// Pure: no I/O; the app publishes the ack.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "core/operator_command.hpp"
#include "core/time.hpp"

namespace fg {

inline constexpr std::size_t kMaxCommandPayload = 4096;
inline constexpr std::size_t kMaxCommandIdBytes = 128;
/// The longest CommandAck parse_ack reads: a `files` page of kMaxListedFiles names.
inline constexpr std::size_t kMaxAckPayload = 64 * 1024;

/// A Command's `id`: absent (null in the ack), an integer or a string.
using CommandId = std::variant<std::monostate, std::int64_t, std::string>;

struct CommandMessage {
    CommandId id;
    OperatorCommand command;
    std::optional<UnixMs> ts;  ///< when the station sent it; absent: no age check
};

struct CommandRejection {
    CommandId id;  ///< when the payload got far enough to have a valid one
    std::string error;
};

/// Command payload -> the operator command and its id, or why not.
std::variant<CommandMessage, CommandRejection> parse_command(std::string_view payload);

/// CommandAck payload for `result` (ok, or ok:false with result.error).
std::string ack_json(const CommandId& id, const CommandResult& result);

/// The Command payload for `command` (firegimbalctl's side), with `ts` when given.
/// op::Raw has no MQTT form: std::invalid_argument.
std::string command_json(const OperatorCommand& command, const CommandId& id,
                         std::optional<UnixMs> ts = std::nullopt);

struct CommandAck {
    CommandId id;
    bool ok = false;
    std::string error;
    std::optional<FileListing> listing;  ///< a `files` answer's "files" and "next"
};

/// A CommandAck payload -> its fields; nullopt when it is not one.
std::optional<CommandAck> parse_ack(std::string_view payload);

/// The id as text for messages: "null", 42, "\"abc\"".
std::string describe_id(const CommandId& id);

}  // namespace fg
