#include "app/command_handler.hpp"

#include <spdlog/spdlog.h>

#include "core/command_message.hpp"
#include "core/control_message.hpp"

namespace fg {

CommandHandler::CommandHandler(Hooks hooks)
    : hooks_(std::move(hooks)), log_limiter_(std::chrono::minutes(1), 1) {}

void CommandHandler::on_message(const std::string& payload, bool retained) {
    auto parsed = parse_command(payload);
    CommandId id;
    CommandResult result;
    if (auto* bad = std::get_if<CommandRejection>(&parsed)) {
        id = bad->id;
        result = CommandResult::failure(bad->error);
    } else {
        auto& message = std::get<CommandMessage>(parsed);
        id = message.id;
        if (retained) {
            result = CommandResult::failure(
                std::string("Command: refused a retained ") + command_name(message.command) +
                " (a retained message comes back on every reconnect, so one-shot commands are "
                "never run from one); allowed: publish the Command with retain off, and clear "
                "the retained one with an empty retained message");
        } else {
            result = hooks_.execute(message.command, "mqtt");
        }
    }
    // Daemon::execute logs what it ran or refused; refusals before it are logged here.
    const bool before_execute = retained || std::holds_alternative<CommandRejection>(parsed);
    if (!result.ok && before_execute) {
        ++refused_;
        if (log_limiter_.allow("refused", Clock::now())) {
            spdlog::warn("mqtt: Command {} refused: {} (payload \"{}\"; {} similar suppressed)",
                         describe_id(id), result.error, escape_payload(payload, 64),
                         log_limiter_.take_suppressed("refused"));
        }
    }
    hooks_.publish_ack(ack_json(id, result));
}

}  // namespace fg
