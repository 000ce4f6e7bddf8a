#pragma once
// Stale and repeated Commands (docs/mqtt-api.md, "Stale and repeated Commands").
//
// The tower's persistent session makes the broker queue QoS 1 Commands while the
// tower is away, and stations resend a Command when no ack comes: an `init` or
// `point` from hours ago must not run when the tower returns, and a resent one
// must not run twice. So, before a Command runs:
//
//   its `id` was answered within remember_for (1 h)  -> Repeat: that first ack again
//   its `ts` is more than max_age before now          -> Expired: ack ok:false "expired"
//   otherwise                                          -> Run; remember() its ack
//
// A Command without `id` cannot be recognised again and one without `ts` has no
// age: each check is skipped when its field is absent. An expired Command is not
// remembered (it never ran: a retry with a fresh `ts` and the same id may run).
// At most max_remembered answers are kept, the oldest forgotten first.
// Pure: the time is passed in, steady for the window and wall (Unix ms) for `ts`.

#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "core/command_message.hpp"
#include "core/config.hpp"
#include "core/time.hpp"

namespace fg {

struct CommandGuardSettings {
    Millis max_age{120000};              ///< [mqtt] command_max_age_s; 0 = no age check
    Millis remember_for{3600000};        ///< a repeated id within this: the first answer
    std::size_t max_remembered = 10000;  ///< answers kept at most
};

/// [mqtt] command_max_age_s; the rest fixed.
CommandGuardSettings command_guard_settings(const Config& c);

namespace guard {
/// New and fresh: run it, then remember() its ack.
struct Run {};
/// Answered before: send this ack again, do not run it.
struct Repeat {
    std::string ack;
};
/// Older than max_age: refuse with "expired".
struct Expired {
    Millis age;
};
}  // namespace guard

using GuardVerdict = std::variant<guard::Run, guard::Repeat, guard::Expired>;

class CommandGuard {
  public:
    explicit CommandGuard(CommandGuardSettings settings);

    /// What to do with a Command carrying `id` and `ts`, arriving at now / wall_now.
    GuardVerdict check(const CommandId& id, std::optional<UnixMs> ts, TimePoint now,
                       UnixMs wall_now);
    /// The ack sent for the Command `id` that ran (nothing for an absent id).
    void remember(const CommandId& id, std::string ack, TimePoint now);
    std::size_t remembered() const { return acks_.size(); }
    const CommandGuardSettings& settings() const { return s_; }

  private:
    void forget_before(TimePoint cutoff);

    CommandGuardSettings s_;
    std::map<CommandId, std::string> acks_;
    std::deque<std::pair<TimePoint, CommandId>> order_;  ///< oldest first
};

}  // namespace fg
