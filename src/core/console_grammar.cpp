#include "core/console_grammar.hpp"

#include <algorithm>
#include <array>
#include <boost/spirit/home/x3.hpp>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/fetch_request.hpp"
#include "core/file_listing.hpp"
#include "core/text.hpp"

namespace fg {

namespace {

namespace x3 = boost::spirit::x3;

// A console word: one of the console's own, or a row of the command table.
enum class Own { Status, Help, Quit };
struct ConsoleWord {
    const CommandSpec* command = nullptr;  ///< null: the console's own word `own`
    Own own = Own::Status;
};

constexpr std::array<std::pair<const char*, Own>, 3> kOwnWords = {
    {{"status", Own::Status}, {"help", Own::Help}, {"quit", Own::Quit}}};

// The keywords, lower case; matched under x3::no_case. Operator commands come
// from the one command table (core/operator_command.hpp), names and aliases.
struct WordTable : x3::symbols<ConsoleWord> {
    WordTable() {
        for (const auto& [word, own] : kOwnWords)
            add(word, ConsoleWord{nullptr, own});
        for (const CommandSpec& spec : command_table()) {
            add(std::string(spec.name), ConsoleWord{&spec, {}});
            if (!spec.alias.empty()) add(std::string(spec.alias), ConsoleWord{&spec, {}});
        }
    }
};

const WordTable& word_table() {
    static const WordTable table;
    return table;
}

std::string word_name(const ConsoleWord& w) {
    if (w.command) return std::string(w.command->name);
    for (const auto& [word, own] : kOwnWords) {
        if (own == w.own) return word;
    }
    return "?";
}

// "allowed: status, point HDG, sweep, pause, capture, init, raw CMD, help, quit"
const std::string& allowed_words() {
    static const std::string text =
        "allowed: status, " + command_list(false, true) + ", help, quit";
    return text;
}

constexpr const char* kHeadingHint =
    "allowed 'point HDG' with HDG a number of degrees in [0, 360), e.g. 'point 200'";

using Iter = const char*;

// Blanks as bytes (not <cctype>), so bytes >= 0x80 are plain data.
const auto blank = x3::omit[x3::char_(" \t\r\n\v\f")];
const auto token = x3::omit[+(x3::char_ - blank)];

void skip_blanks(Iter& it, Iter last) {
    x3::parse(it, last, *blank);
}

// [it, last) without leading and trailing blanks.
std::string_view rest_trimmed(Iter it, Iter last) {
    return trim(std::string_view(it, static_cast<std::size_t>(last - it)));
}

ConsoleError error(std::string message) {
    return ConsoleError{std::move(message)};
}

ConsoleParse parse_heading(const CommandSpec& spec, Iter it, Iter last) {
    const std::string_view arg = rest_trimmed(it, last);
    if (arg.empty()) return error("'point' needs a heading: " + std::string(kHeadingHint));
    double heading = 0.0;
    Iter p = it;
    skip_blanks(p, last);
    const bool whole = x3::parse(p, last, x3::double_ >> *blank >> x3::eoi, heading);
    if (!whole || !std::isfinite(heading)) {
        return error("'point': " + console_quote(arg) + " is not a heading: " + kHeadingHint);
    }
    return ConsoleCommand{spec.make(heading, {})};
}

ConsoleParse parse_line(const CommandSpec& spec, Iter it, Iter last) {
    const std::string_view arg = rest_trimmed(it, last);
    if (arg.empty()) {
        return error(
            "'raw' needs the line to send to the motor controller: allowed 'raw CMD', "
            "e.g. 'raw p'");
    }
    return ConsoleCommand{spec.make(0.0, arg)};
}

ConsoleParse parse_fetch(Iter it, Iter last) {
    auto fetch = parse_fetch_words(rest_trimmed(it, last));
    if (auto* bad = std::get_if<std::string>(&fetch)) return error("'fetch': " + *bad);
    return ConsoleCommand{OperatorCommand{std::get<op::Fetch>(std::move(fetch))}};
}

ConsoleParse parse_files(Iter it, Iter last) {
    auto files = parse_files_words(rest_trimmed(it, last));
    if (auto* bad = std::get_if<std::string>(&files)) return error("'files': " + *bad);
    return ConsoleCommand{OperatorCommand{std::get<op::Files>(files)}};
}

ConsoleParse no_argument(const ConsoleWord& w, Iter it, Iter last, ConsoleCommand command) {
    const std::string_view arg = rest_trimmed(it, last);
    if (!arg.empty()) {
        return error("'" + word_name(w) + "' takes no argument, got " + console_quote(arg) +
                     ": allowed '" + word_name(w) + "' alone");
    }
    return command;
}

ConsoleParse parse_arguments(const ConsoleWord& w, Iter it, Iter last) {
    if (const CommandSpec* spec = w.command) {
        switch (spec->arg) {
            case CommandArg::Heading:
                return parse_heading(*spec, it, last);
            case CommandArg::Line:
                return parse_line(*spec, it, last);
            case CommandArg::File:
                return parse_fetch(it, last);
            case CommandArg::Span:
                return parse_files(it, last);
            case CommandArg::None:
                return no_argument(w, it, last, spec->make(0.0, {}));
        }
    }
    switch (w.own) {
        case Own::Status:
            return no_argument(w, it, last, console::Status{});
        case Own::Help:
            return no_argument(w, it, last, console::Help{});
        case Own::Quit:
            return no_argument(w, it, last, console::Quit{});
    }
    return error(allowed_words());
}

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

void telemetry_lines(std::ostringstream& out, const std::optional<MotorTelemetry>& t) {
    if (!t) {
        out << "telemetry: none yet\n";
        return;
    }
    out << "heading " << fixed(t->hdg, 2) << " deg, is_moving " << t->is_moving
        << ", control_status " << t->control_status << ", Xenc " << t->Xenc << ", Xerr " << t->Xerr
        << "\n";
    out << "stall " << t->sgt_stat << " (sgt_val " << t->sgt_val << "), deviation "
        << t->deviation_warn << ", temp " << fixed(t->temp, 1) << " C, humidity "
        << fixed(t->humid, 1) << " %, fan_pwm " << t->fan_pwm << "\n";
}

template <typename Map, typename Show>
void map_line(std::ostringstream& out, const Map& m, Show show) {
    if (m.empty()) out << " none";
    bool first = true;
    for (const auto& [name, value] : m) {
        out << (first ? " " : ", ") << name << " " << show(value);
        first = false;
    }
}

}  // namespace

ConsoleParse parse_console_line(std::string_view line) {
    Iter it = line.data();
    const Iter last = line.data() + line.size();
    skip_blanks(it, last);
    if (it == last) return ConsoleCommand{console::Empty{}};
    ConsoleWord w{};
    Iter after = it;
    if (!x3::parse(after, last, x3::no_case[word_table()] >> &(blank | x3::eoi), w)) {
        Iter end = it;
        x3::parse(end, last, token);
        const std::string_view word(it, static_cast<std::size_t>(end - it));
        return error("unknown command " + console_quote(word) + ": " + allowed_words());
    }
    return parse_arguments(w, after, last);
}

const std::string& console_help() {
    static const std::string text = [] {
        std::string t = "commands (case does not matter):\n";
        const auto row = [&t](const std::string& usage, std::string_view help) {
            t += "  " + usage + std::string(usage.size() < 12 ? 12 - usage.size() : 1, ' ');
            t += std::string(help) + "\n";
        };
        row("status", "summary of the tower's Status");
        for (const CommandSpec& spec : command_table())
            row(spec.usage(), spec.help);
        row("help", "this list");
        row("quit", "shut down as on SIGTERM");
        return t;
    }();
    return text;
}

std::string console_status_text(const StatusReport& s) {
    std::ostringstream out;
    out << "tower " << s.tower << " (firegimbal " << s.version << "), up " << fixed(s.uptime_s, 0)
        << " s\n";
    out << "mode " << s.mode;
    if (s.target_heading) out << ", target " << fixed(*s.target_heading, 2) << " deg";
    out << "\n";
    telemetry_lines(out, s.telemetry);
    out << "serial " << (s.serial_open ? "open" : "closed") << "; cameras:";
    map_line(out, s.cameras_online, [](bool on) { return on ? "online" : "offline"; });
    out << "\nqueues:";
    map_line(out, s.queue_depths, [](std::size_t d) { return std::to_string(d); });
    out << "; outbox " << s.outbox_depth << "\n";
    const Counters& c = s.counters;
    out << "telemetry lines " << c.telemetry_lines << " (rejected " << c.telemetry_rejected
        << "); cycles " << c.cycles_completed << " (aborted " << c.cycles_aborted << ")\n";
    out << "frames saved " << c.frames_saved << ", dropped " << c.frames_dropped << ", failed "
        << c.frames_failed << "; events published " << c.events_published << ", dropped "
        << c.events_dropped << "; serial reopens " << c.serial_reopens << "\n";
    out << "last error: " << (s.last_error.empty() ? "none" : s.last_error) << "\n";
    return out.str();
}

std::string console_quote(std::string_view text, std::size_t max) {
    std::string out = "'";
    const std::size_t n = std::min(text.size(), max);
    for (std::size_t i = 0; i < n; ++i) {
        const auto b = static_cast<unsigned char>(text[i]);
        if (b >= 0x20 && b < 0x7f) {
            out += static_cast<char>(b);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", b);
            out += buf;
        }
    }
    if (text.size() > max) out += "...";
    return out + "'";
}

}  // namespace fg
