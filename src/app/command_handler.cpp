#include "app/command_handler.hpp"

#include <spdlog/spdlog.h>

#include "core/command_message.hpp"
#include "core/control_message.hpp"
#include "io/wall_clock.hpp"

namespace fg {

CommandHandler::CommandHandler(Hooks hooks, CommandGuardSettings guard)
    : hooks_(std::move(hooks)), guard_(guard), log_limiter_(std::chrono::minutes(1), 2) {}

void CommandHandler::on_message(const std::string& payload, bool retained) {
    auto parsed = parse_command(payload);
    if (auto* bad = std::get_if<CommandRejection>(&parsed)) {
        log_refusal(bad->id, bad->error, payload);
        return hooks_.publish_ack(ack_json(bad->id, CommandResult::failure(bad->error)));
    }
    auto& message = std::get<CommandMessage>(parsed);
    if (retained) {
        const std::string error =
            std::string("Command: refused a retained ") + command_name(message.command) +
            " (a retained message comes back on every reconnect, so one-shot commands are "
            "never run from one); allowed: publish the Command with retain off, and clear "
            "the retained one with an empty retained message";
        log_refusal(message.id, error, payload);
        return hooks_.publish_ack(ack_json(message.id, CommandResult::failure(error)));
    }
    hooks_.publish_ack(answer(message));
}

std::string CommandHandler::answer(const CommandMessage& message) {
    const auto now = Clock::now();
    const UnixMs wall = unix_now_ms();
    const GuardVerdict verdict = guard_.check(message.id, message.ts, now, wall);
    if (const auto* repeat = std::get_if<guard::Repeat>(&verdict)) {
        spdlog::info("mqtt: Command {} ({}) seen before: its first answer sent again, not run",
                     describe_id(message.id), command_name(message.command));
        return repeat->ack;
    }
    if (const auto* expired = std::get_if<guard::Expired>(&verdict)) {
        ++refused_;
        if (log_limiter_.allow("expired", now)) {
            spdlog::warn(
                "mqtt: Command {} ({}) refused: expired (sent at ts {}, {:.1f} s ago; [mqtt] "
                "command_max_age_s = {:.0f}; {} similar suppressed)",
                describe_id(message.id), command_name(message.command), *message.ts,
                std::chrono::duration<double>(expired->age).count(),
                std::chrono::duration<double>(guard_.settings().max_age).count(),
                log_limiter_.take_suppressed("expired"));
        }
        return ack_json(message.id, CommandResult::failure("expired"));
    }
    // Daemon::execute logs what it ran or refused.
    std::string ack = ack_json(message.id, hooks_.execute(message.command, "mqtt"));
    // A listing changes nothing, so a repeat may run again; remembering its page (up to
    // 25 KB) for every id would let a chatty station fill the guard's memory.
    if (!only_reads(message.command)) guard_.remember(message.id, ack, now);
    return ack;
}

// Refusals before Daemon::execute are logged here (it logs its own).
void CommandHandler::log_refusal(const CommandId& id, const std::string& error,
                                 const std::string& payload) {
    ++refused_;
    if (log_limiter_.allow("refused", Clock::now())) {
        spdlog::warn("mqtt: Command {} refused: {} (payload \"{}\"; {} similar suppressed)",
                     describe_id(id), error, escape_payload(payload, 64),
                     log_limiter_.take_suppressed("refused"));
    }
}

}  // namespace fg
