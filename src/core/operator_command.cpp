#include "core/operator_command.hpp"

#include <array>

namespace fg {

namespace {

template <typename T>
OperatorCommand make_bare(double, std::string_view) {
    return T{};
}

OperatorCommand make_point(double heading, std::string_view) {
    return op::Point{heading};
}

OperatorCommand make_raw(double, std::string_view line) {
    return op::Raw{std::string(line)};
}

// The parsers check the file and the chunks first (core/fetch_request.hpp); this only
// carries the already checked file name.
OperatorCommand make_fetch(double, std::string_view file) {
    return op::Fetch{std::string(file), {}};
}

// Index = the OperatorCommand alternative's index, so command_spec() is a lookup.
constexpr std::array<CommandSpec, std::variant_size_v<OperatorCommand>> kTable = {{
    {"point", "", CommandArg::Heading, true,
     "point at heading HDG degrees [0, 360) and capture there", make_point},
    {"sweep", "", CommandArg::None, true, "back to the automatic sweep", make_bare<op::Sweep>},
    {"pause", "", CommandArg::None, true, "stop capturing; the gimbal stays where it is",
     make_bare<op::Pause>},
    {"capture", "", CommandArg::None, true, "one capture cycle now, whatever the mode",
     make_bare<op::Capture>},
    {"init", "", CommandArg::None, true, "run the endstop-finding (homing) sequence",
     make_bare<op::Init>},
    {"raw", "", CommandArg::Line, false, "send the line CMD to the motor controller (logged)",
     make_raw},
    {"fetch", "", CommandArg::File, true,
     "send the saved image FILE (RGB/1765572000123.jxl) to the station in chunks; optional "
     "chunk indices resend only those",
     make_fetch},
    {"files", "", CommandArg::Span, true,
     "list the saved images captured from SINCE to UNTIL (Unix ms; default: all), oldest "
     "first",
     make_bare<op::Files>},
}};

char lower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool same_word(std::string_view a, std::string_view b, bool ignore_case) {
    if (a.empty() || a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (ignore_case ? lower(a[i]) != lower(b[i]) : a[i] != b[i]) return false;
    }
    return true;
}

}  // namespace

std::string CommandSpec::usage() const {
    std::string s(name);
    if (arg == CommandArg::Heading) s += " HDG";
    if (arg == CommandArg::Line) s += " CMD";
    if (arg == CommandArg::File) s += " FILE [CHUNK...]";
    if (arg == CommandArg::Span) s += " [SINCE [UNTIL]]";
    return s;
}

std::span<const CommandSpec> command_table() {
    return kTable;
}

const CommandSpec* find_command(std::string_view word, bool ignore_case) {
    for (const CommandSpec& spec : kTable) {
        if (same_word(spec.name, word, ignore_case) || same_word(spec.alias, word, ignore_case)) {
            return &spec;
        }
    }
    return nullptr;
}

const CommandSpec& command_spec(const OperatorCommand& command) {
    return kTable[command.index()];
}

const char* command_name(const OperatorCommand& c) {
    return command_spec(c).name.data();  // the literals are NUL-terminated
}

bool only_reads(const OperatorCommand& c) {
    return std::holds_alternative<op::Files>(c);
}

std::string command_list(bool mqtt_only, bool with_args) {
    std::string s;
    for (const CommandSpec& spec : kTable) {
        if (mqtt_only && !spec.over_mqtt) continue;
        s += (s.empty() ? "" : ", ") + (with_args ? spec.usage() : std::string(spec.name));
    }
    return s;
}

}  // namespace fg
