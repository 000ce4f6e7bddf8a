// libFuzzer target: any bytes as a console line either parse to a command or are
// refused with a message that says something; a point heading is always finite, a
// raw line is never empty, and messages never carry a control byte to the terminal.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/console_grammar.hpp"

namespace {

void check_command(const fg::ConsoleCommand& c) {
    const auto* op = std::get_if<fg::OperatorCommand>(&c);
    if (op == nullptr) return;
    if (const auto* p = std::get_if<fg::op::Point>(op)) {
        if (!std::isfinite(p->heading_deg)) std::abort();
    }
    if (const auto* r = std::get_if<fg::op::Raw>(op)) {
        if (r->line.empty()) std::abort();
    }
}

void check_message(std::string_view m) {
    if (m.empty()) std::abort();
    for (const char ch : m) {
        const auto b = static_cast<unsigned char>(ch);
        if (b < 0x20 || b >= 0x7f) std::abort();  // console_quote must have escaped it
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view line(reinterpret_cast<const char*>(data), size);
    const fg::ConsoleParse parsed = fg::parse_console_line(line);
    if (const auto* e = std::get_if<fg::ConsoleError>(&parsed)) {
        check_message(e->message);
    } else {
        check_command(std::get<fg::ConsoleCommand>(parsed));
    }
    return 0;
}
