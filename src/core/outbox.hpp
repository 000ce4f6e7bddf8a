#pragma once
// Messages waiting for the broker's acknowledgement, in order, bounded.
// Pure logic: the app feeds it connect/ack events. (Issue 4 makes it durable.)
//
// A message is queued, then taken for sending (in flight, at most
// max_in_flight at once), then acknowledged and removed. A lost connection
// puts every in-flight message back in front, in its original order. When
// full, the oldest message is dropped and counted.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace fg {

struct OutboxMessage {
    std::uint64_t seq = 0;  ///< assigned by push, increasing
    std::string topic;
    std::string payload;
};

class Outbox {
public:
    Outbox(std::size_t max_messages, std::size_t max_in_flight);

    /// Returns the sequence number given to the message.
    std::uint64_t push(std::string topic, std::string payload);
    /// The next message to publish, marked in flight; nullopt when none or the window is full.
    std::optional<OutboxMessage> take_next();
    /// The broker acknowledged seq: forget it. Unknown seq is ignored.
    void acknowledge(std::uint64_t seq);
    /// Publishing seq failed: it goes back in front, to be sent again.
    void retry(std::uint64_t seq);
    /// The connection was lost: everything in flight is to be sent again.
    void connection_lost();

    std::size_t size() const;  ///< queued + in flight
    std::size_t in_flight() const;
    std::uint64_t dropped() const;

private:
    struct Entry {
        OutboxMessage msg;
        bool in_flight = false;
    };
    std::deque<Entry> entries_;  // oldest first
    std::size_t max_messages_;
    std::size_t max_in_flight_;
    std::uint64_t next_seq_ = 1;
    std::uint64_t dropped_ = 0;
};

}  // namespace fg
