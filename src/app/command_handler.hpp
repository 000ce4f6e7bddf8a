#pragma once
// The daemon's side of the JSON `Command` topic (docs/mqtt-api.md): payload ->
// core::parse_command -> core::CommandGuard -> Daemon::execute (through
// `execute`) -> CommandAck.
//
// Retained Commands are refused, never run: MQTT redelivers a retained message
// on every (re)subscription, so running one would repeat a one-shot command
// (a capture, a homing run) on every reconnect. A broker forwards a message
// published live with the retain flag cleared, so a live publish still runs
// once; only the stored copy replayed on (re)subscription is refused.
//
// Stale and repeated Commands (queued by the broker while the tower was away,
// or resent by a station that saw no ack) are answered by the guard: one older
// than [mqtt] command_max_age_s is refused as "expired", a repeated id gets its
// first ack again without running again.
//
// Threads: everything runs on the control thread (the BrokerSession posts
// Paho's callbacks there); the hooks are called synchronously.

#include <functional>
#include <string>

#include "core/command_guard.hpp"
#include "core/operator_command.hpp"
#include "core/rate_limiter.hpp"

namespace fg {

class CommandHandler {
  public:
    struct Hooks {
        /// Carries the command out (Daemon::execute); `source` names it in the log.
        std::function<CommandResult(const OperatorCommand&, const std::string& source)> execute;
        /// Publishes the CommandAck payload (QoS 1, not retained).
        std::function<void(const std::string& payload)> publish_ack;
    };

    explicit CommandHandler(Hooks hooks, CommandGuardSettings guard = {});

    /// One message on the Command topic. Always answers with exactly one ack.
    void on_message(const std::string& payload, bool retained);

    /// Bad or retained payloads refused before execute: Status counters.commands_refused.
    std::uint64_t refused() const { return refused_; }

  private:
    /// A well-formed, live Command: the guard's verdict, then run it or not.
    std::string answer(const CommandMessage& message);
    void log_refusal(const CommandId& id, const std::string& error, const std::string& payload);

    Hooks hooks_;
    CommandGuard guard_;
    KeyedRateLimiter log_limiter_;
    std::uint64_t refused_ = 0;
};

}  // namespace fg
