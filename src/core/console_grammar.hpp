#pragma once
// The operator console's language: one command per line, typed on stdin.
//
//   line     := blank* [ command ] blank*
//   command  := "status" | "sweep" | "pause" | "capture" | "init" | "help" | "quit"
//             | "point" blank+ HEADING          ; a finite decimal number of degrees
//             | "raw" blank+ TEXT               ; the rest of the line, sent verbatim
//   blank    := space, tab, CR, LF, VT, FF
//
// Keywords are case-insensitive and must be whole words ("points" is not "point").
// A blank line parses to console::Empty. The heading's range is checked where every
// source's commands are checked (Daemon::execute), so the console, MQTT and the
// ControlCode/TargetHDG topics refuse the same values with the same words.
//
// Pure (Boost.Spirit X3 over the line's bytes): no I/O, no allocation beyond the result.

#include <string>
#include <string_view>
#include <variant>

#include "core/messages.hpp"
#include "core/operator_command.hpp"

namespace fg {

namespace console {
struct Status {};  ///< print a summary of the daemon's Status
struct Help {};    ///< print the list of commands
struct Quit {};    ///< shut down as on SIGTERM
struct Empty {};   ///< a blank line: nothing to do
}  // namespace console

/// What one console line asks for: an operator command (handed to Daemon::execute)
/// or one of the console's own.
using ConsoleCommand =
    std::variant<OperatorCommand, console::Status, console::Help, console::Quit, console::Empty>;

struct ConsoleError {
    std::string message;  ///< names what was not understood and lists what is allowed
};

using ConsoleParse = std::variant<ConsoleCommand, ConsoleError>;

/// Parses one line (without or with its terminator). Never throws.
ConsoleParse parse_console_line(std::string_view line);

/// The answer to `help`: every command with a one-line description.
const std::string& console_help();

/// The answer to `status`: a human-readable summary of a StatusReport, several lines,
/// each ending in '\n'.
std::string console_status_text(const StatusReport& s);

/// `text` quoted for a message: printable ASCII kept, every other byte as \xNN, cut
/// after `max` bytes with "...", so a stray control sequence cannot reach the terminal.
std::string console_quote(std::string_view text, std::size_t max = 40);

}  // namespace fg
