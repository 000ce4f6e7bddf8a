#pragma once
// Messages waiting for the broker's acknowledgement, in order, bounded by a
// count and by bytes. Pure logic: the app feeds it connect/ack events and
// mirrors it in a durable journal (io/outbox_store.hpp).
//
// A message is queued, then taken for sending (in flight, at most
// max_in_flight at once), then acknowledged and removed. A lost connection
// puts every in-flight message back in front, in its original order. When
// either bound would be passed, the oldest messages are dropped and counted;
// take_evicted() hands their sequence numbers to whoever mirrors the outbox.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace fg {

struct OutboxMessage {
    std::uint64_t seq = 0;  ///< assigned by push, increasing; survives restarts via restore()
    std::string topic;
    std::string payload;
};

class Outbox {
  public:
    /// max_bytes bounds the sum of payload sizes; a single message larger than
    /// it is still kept (alone), so nothing is refused for its size.
    Outbox(std::size_t max_messages, std::size_t max_in_flight,
           std::size_t max_bytes = std::numeric_limits<std::size_t>::max());

    /// Returns the sequence number given to the message (== next_seq() before the call).
    std::uint64_t push(std::string topic, std::string payload);
    /// Puts back a message recovered from the journal (keeps its seq). Messages
    /// must come oldest first; the bounds apply (evicting the oldest).
    void restore(OutboxMessage msg);
    /// The next message to publish, marked in flight; nullopt when none or the window is full.
    std::optional<OutboxMessage> take_next();
    /// The broker acknowledged seq: forget it. Unknown seq is ignored (returns false).
    bool acknowledge(std::uint64_t seq);
    /// Publishing seq failed: it goes back before every newer queued message, to be sent
    /// again (several failures keep their push order, whatever order they are reported in).
    void retry(std::uint64_t seq);
    /// The connection was lost: everything in flight is to be sent again.
    void connection_lost();
    /// Sequence numbers dropped by the bounds since the last call, oldest first.
    std::vector<std::uint64_t> take_evicted();
    /// Every message held, oldest first (for compacting the journal).
    std::vector<OutboxMessage> snapshot() const;

    /// The seq the next push gets; raise it (never lower) after a restart.
    std::uint64_t next_seq() const { return next_seq_; }
    void set_next_seq(std::uint64_t seq);

    std::size_t size() const;  ///< queued + in flight
    std::size_t bytes() const { return bytes_; }
    std::size_t in_flight() const;
    std::uint64_t dropped() const;

  private:
    struct Entry {
        OutboxMessage msg;
        bool in_flight = false;
    };
    void make_room(std::size_t incoming_bytes);
    void append(OutboxMessage msg);

    std::deque<Entry> entries_;  // oldest first
    std::size_t max_messages_;
    std::size_t max_in_flight_;
    std::size_t max_bytes_;
    std::size_t bytes_ = 0;
    std::uint64_t next_seq_ = 1;
    std::uint64_t dropped_ = 0;
    std::vector<std::uint64_t> evicted_;
};

}  // namespace fg
