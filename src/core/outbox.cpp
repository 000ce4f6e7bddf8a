#include "core/outbox.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace fg {

// Invariant: the in-flight entries are a prefix of entries_ (take_next takes
// the first queued entry, retry moves its entry into the queued part, before
// every newer entry). So the in-flight count is a binary search, not a scan of a backlog
// that can hold a million messages.

namespace {

template <typename Deque>
auto first_queued(Deque& entries) {
    return std::partition_point(entries.begin(), entries.end(),
                                [](const auto& e) { return e.in_flight; });
}

template <typename Deque>
auto find_seq(Deque& entries, std::uint64_t seq) {
    // Acks arrive roughly in order, so the entry is almost always near the front.
    return std::find_if(entries.begin(), entries.end(),
                        [seq](const auto& e) { return e.msg.seq == seq; });
}

}  // namespace

Outbox::Outbox(std::size_t max_messages, std::size_t max_in_flight, std::size_t max_bytes)
    : max_messages_(max_messages), max_in_flight_(max_in_flight), max_bytes_(max_bytes) {
    if (max_messages == 0) {
        throw std::invalid_argument("Outbox: max_messages must be at least 1, got 0");
    }
    if (max_in_flight == 0) {
        throw std::invalid_argument("Outbox: max_in_flight must be at least 1, got 0");
    }
    if (max_bytes == 0) {
        throw std::invalid_argument("Outbox: max_bytes must be at least 1, got 0");
    }
}

// The oldest go, even when in flight: a later ack or retry for one of them is
// then unknown and ignored, so it is never sent again.
void Outbox::make_room(std::size_t incoming_bytes) {
    while (!entries_.empty() &&
           (entries_.size() >= max_messages_ || bytes_ + incoming_bytes > max_bytes_)) {
        bytes_ -= entries_.front().msg.payload.size();
        evicted_.push_back(entries_.front().msg.seq);
        entries_.pop_front();
        ++dropped_;
    }
}

void Outbox::append(OutboxMessage msg) {
    make_room(msg.payload.size());
    bytes_ += msg.payload.size();
    entries_.push_back(Entry{std::move(msg), false});
}

std::uint64_t Outbox::push(std::string topic, std::string payload) {
    const std::uint64_t seq = next_seq_++;
    append(OutboxMessage{seq, std::move(topic), std::move(payload)});
    return seq;
}

void Outbox::restore(OutboxMessage msg) {
    if (!entries_.empty() && msg.seq <= entries_.back().msg.seq) {
        throw std::invalid_argument("Outbox::restore: seq " + std::to_string(msg.seq) +
                                    " not after " + std::to_string(entries_.back().msg.seq));
    }
    set_next_seq(msg.seq + 1);
    append(std::move(msg));
}

void Outbox::set_next_seq(std::uint64_t seq) {
    next_seq_ = std::max(next_seq_, seq);
}

std::vector<std::uint64_t> Outbox::take_evicted() {
    return std::exchange(evicted_, {});
}

std::vector<OutboxMessage> Outbox::snapshot() const {
    std::vector<OutboxMessage> v;
    v.reserve(entries_.size());
    for (const auto& e : entries_)
        v.push_back(e.msg);
    return v;
}

std::optional<OutboxMessage> Outbox::take_next() {
    auto it = first_queued(entries_);
    if (it == entries_.end()) return std::nullopt;
    if (static_cast<std::size_t>(it - entries_.begin()) >= max_in_flight_) return std::nullopt;
    it->in_flight = true;
    return it->msg;
}

bool Outbox::acknowledge(std::uint64_t seq) {
    // Also honoured for a message back in the queue after connection_lost:
    // the broker has it, so sending it again would only duplicate it.
    auto it = find_seq(entries_, seq);
    if (it == entries_.end()) return false;
    bytes_ -= it->msg.payload.size();
    entries_.erase(it);
    return true;
}

void Outbox::retry(std::uint64_t seq) {
    auto it = find_seq(entries_, seq);
    if (it == entries_.end() || !it->in_flight) return;
    Entry entry = std::move(*it);
    entry.in_flight = false;
    entries_.erase(it);
    // Before every newer queued entry, after older ones retried before it: failures of
    // several in-flight messages reported oldest first must not reverse them.
    const auto newer = std::find_if(first_queued(entries_), entries_.end(),
                                    [&](const Entry& e) { return e.msg.seq > entry.msg.seq; });
    entries_.insert(newer, std::move(entry));
}

void Outbox::connection_lost() {
    for (auto& e : entries_)
        e.in_flight = false;
    // Undo any reordering by retry(): resend strictly in push order.
    std::stable_sort(entries_.begin(), entries_.end(),
                     [](const Entry& a, const Entry& b) { return a.msg.seq < b.msg.seq; });
}

std::size_t Outbox::size() const {
    return entries_.size();
}

std::size_t Outbox::in_flight() const {
    return static_cast<std::size_t>(first_queued(entries_) - entries_.begin());
}

std::uint64_t Outbox::dropped() const {
    return dropped_;
}

}  // namespace fg
