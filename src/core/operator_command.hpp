#pragma once
// What an operator can ask of the tower, whichever way it arrives (the MQTT
// Command topic, the console, the plain ControlCode/TargetHDG topics). Every
// source turns its input into one of these and hands it to the daemon's one
// execute(), so the behaviour and the error texts are the same everywhere.
//
// The vocabulary is ONE table, command_table() (operator_command.cpp): every
// parser (the console grammar, the Command JSON, firegimbalctl) looks words up
// in it, and every help text and "allowed: ..." list is written from it.
//
//   name     alias  argument  over MQTT  help
//   point           HDG       yes        point at heading HDG degrees [0, 360) ...
//   sweep                     yes        back to the automatic sweep
//   pause                     yes        stop capturing; the gimbal stays where it is
//   capture                   yes        one capture cycle now, whatever the mode
//   init                      yes        run the endstop-finding (homing) sequence
//   raw             CMD       no         send the line CMD to the motor controller
//   fetch           FILE      yes        send a saved image to the station in chunks
//                                        (issue 14; JSON "file" and optional "chunks")
//   files           SPAN      yes        list the saved images of a span of capture times
//                                        (core/file_listing.hpp; JSON "since", "until",
//                                        "limit"); the answer carries the names

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/time.hpp"

namespace fg {

/// The most names one `files` answer holds (about 25 bytes each), and its default.
inline constexpr std::uint32_t kMaxListedFiles = 1000;
inline constexpr std::uint32_t kDefaultListedFiles = 500;

namespace op {
struct Point {
    double heading_deg;  ///< [0, 360)
};
struct Sweep {};
struct Pause {};
struct Capture {};  ///< one capture cycle now, whatever the mode
struct Init {};     ///< the endstop-finding sequence
struct Raw {
    std::string line;  ///< sent to the motor controller verbatim (logged)
};
/// Send a saved image in chunks on Image/<camera>, whatever [delivery] mode says.
struct Fetch {
    std::string file;                   ///< `<camera>/<ms>.jxl` (core/fetch_request.hpp)
    std::vector<std::uint32_t> chunks;  ///< ascending, no duplicates; empty: every chunk
    bool operator==(const Fetch&) const = default;
};
/// List the saved images with since <= capture time < until (core/file_listing.hpp).
struct Files {
    UnixMs since = 0;
    std::optional<UnixMs> until;                ///< nullopt: up to the newest
    std::uint32_t limit = kDefaultListedFiles;  ///< names in one answer, [1, kMaxListedFiles]
    bool operator==(const Files&) const = default;
};
}  // namespace op

using OperatorCommand = std::variant<op::Point, op::Sweep, op::Pause, op::Capture, op::Init,
                                     op::Raw, op::Fetch, op::Files>;

/// What a `files` command answers: a page of saved images (the ack's "files", "next").
struct FileListing {
    std::vector<std::string> files;  ///< "<camera>/<ms>.jxl", oldest first
    std::optional<UnixMs> next;      ///< `since` of the next page; nullopt: none
    bool operator==(const FileListing&) const = default;
};

struct CommandResult {
    bool ok = true;
    std::string error;                   ///< when !ok: what was wrong and what is allowed
    std::optional<FileListing> listing;  ///< `files` only: what it found

    static CommandResult success() { return {}; }
    static CommandResult failure(std::string why) { return {false, std::move(why), {}}; }
};

/// What a command word takes after it.
enum class CommandArg {
    None,
    Heading,  ///< a number of degrees ("point HDG", JSON "heading")
    Line,     ///< the rest of the line, verbatim ("raw CMD"; console only)
    File,     ///< a saved image and optional chunk indices ("fetch FILE [CHUNK...]")
    Span,     ///< capture times, Unix ms ("files [SINCE [UNTIL]]", JSON "since"/"until")
};

/// One row of the vocabulary.
struct CommandSpec {
    std::string_view name;   ///< the console word, the JSON "cmd", firegimbalctl's command
    std::string_view alias;  ///< another accepted spelling; empty: none
    CommandArg arg;
    bool over_mqtt;         ///< false: console only (a raw line has no MQTT form)
    std::string_view help;  ///< one line, for every help text
    /// The command, given its argument (the heading or the line; the other is ignored).
    OperatorCommand (*make)(double heading_deg, std::string_view line);

    bool takes_heading() const { return arg == CommandArg::Heading; }
    /// "point HDG", "raw CMD", "sweep": how help texts and error lists show it.
    std::string usage() const;
};

/// Every operator command, in the order help texts list them.
std::span<const CommandSpec> command_table();

/// The row whose name or alias is `word`; nullptr when none. `ignore_case`: ASCII
/// letters match either case (the console); the JSON `cmd` is exact.
const CommandSpec* find_command(std::string_view word, bool ignore_case = false);

/// The row of `command`.
const CommandSpec& command_spec(const OperatorCommand& command);

/// "point", "sweep", ...: for logs and acknowledgements.
const char* command_name(const OperatorCommand& c);
/// True for a command that only reads (`files`): it changes no state, so the daemon
/// publishes no Status after it and the repeat guard does not keep its answer.
bool only_reads(const OperatorCommand& c);

/// The commands as a list for an error or help: "point HDG, sweep, ..." (with_args)
/// or "point, sweep, ..."; mqtt_only leaves out the console-only ones.
std::string command_list(bool mqtt_only, bool with_args);

}  // namespace fg
