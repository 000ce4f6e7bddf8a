// libFuzzer target for the MQTT Command topic: bytes -> parse_command, and the
// CommandAck path (ack_json -> parse_ack) the tower and firegimbalctl share.
//
// Invariants (any violation aborts, which libFuzzer reports as a crash):
// - a refusal always says "Command: ..." and its ack is JSON that parse_ack reads back,
//   with the same id and ok == false;
// - an accepted command is one of point/sweep/pause/capture/init (never raw), its
//   heading is finite, and command_json(parse(x)) parses again to the same command and id;
// - parse_ack never throws on any bytes.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/command_message.hpp"
#include "fuzz_check.hpp"

namespace {

using fg::fuzz::check;

void check_refusal(const fg::CommandRejection& r, std::string_view payload) {
    check(r.error.starts_with("Command: "), "refusal without the topic name", payload);
    const auto ack = fg::parse_ack(fg::ack_json(r.id, fg::CommandResult::failure(r.error)));
    check(ack.has_value(), "refusal ack does not parse", payload);
    check(!ack->ok && ack->id == r.id, "refusal ack lost its id or ok flag", payload);
}

void check_accepted(const fg::CommandMessage& m, std::string_view payload) {
    check(!std::holds_alternative<fg::op::Raw>(m.command), "raw command from MQTT", payload);
    if (const auto* p = std::get_if<fg::op::Point>(&m.command)) {
        check(std::isfinite(p->heading_deg), "non-finite heading", payload);
    }
    const auto again = fg::parse_command(fg::command_json(m.command, m.id, m.ts));
    const auto* m2 = std::get_if<fg::CommandMessage>(&again);
    check(m2 != nullptr, "command_json output refused", payload);
    check(m2->id == m.id && m2->ts == m.ts && m2->command.index() == m.command.index(),
          "round trip changed it", payload);
    const auto ack = fg::parse_ack(fg::ack_json(m.id, fg::CommandResult::success()));
    check(ack && ack->ok && ack->id == m.id, "ok ack does not round-trip", payload);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view payload(reinterpret_cast<const char*>(data), size);
    const auto parsed = fg::parse_command(payload);
    if (const auto* r = std::get_if<fg::CommandRejection>(&parsed)) {
        check_refusal(*r, payload);
    } else {
        check_accepted(std::get<fg::CommandMessage>(parsed), payload);
    }
    (void)fg::parse_ack(payload);
    return 0;
}
