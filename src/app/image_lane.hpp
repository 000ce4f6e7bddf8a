#pragma once
// The image lane (issue 14, docs/delivery.md "Full mode"): saved files sent in chunks on
// Image/<camera>, behind the CamEvents, at a capped rate, resumable.
//
// Each chunk to send is a record (core/chunk_record.hpp: which file, which chunk, the
// layout and the file's SHA-256), not a copy of its bytes: the file on disk is the
// source, read when the chunk goes. The records live in a second durable outbox, an
// Outbox in memory mirrored by its own journal `<outbox_dir>/images/outbox.journal` (the
// CamEvent journal's format and damage rules, io/outbox_store.hpp): a file's records are
// journaled in one write and one fsync when it is queued, and each leaves the journal when
// the broker acknowledges its chunk. A broker outage or a restart therefore resumes at
// the first unacknowledged chunk; at most the one chunk in flight is sent twice.
//
// One chunk is in flight at a time (the window), and the next goes only when the
// RatePacer allows ([delivery] max_kbps): so a CamEvent published meanwhile waits behind
// at most one chunk on the TCP connection. The BrokerSession pumps the lane only when no
// CamEvent is waiting to be published.
//
// A record whose file is gone (retention, a person) or unreadable is dropped, logged and
// counted (chunks_failed); the station fetches the file again if it still wants it.
//
// Threads: the control thread only (the io_context's), like BrokerSession.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>

#include "core/chunk_record.hpp"
#include "core/operator_command.hpp"
#include "core/outbox.hpp"
#include "core/rate_pacer.hpp"
#include "io/mqtt_link.hpp"
#include "io/outbox_store.hpp"

namespace fg {

struct ImageLaneSettings {
    std::string tower;
    std::filesystem::path root;         ///< [storage] root: where the files are
    std::filesystem::path journal_dir;  ///< <outbox_dir>/images
    std::uint64_t chunk_bytes = 256 * 1024;
    std::uint64_t bytes_per_second = 0;  ///< 0: no cap
    std::size_t max_records = 1'000'000;
};

struct ImageLaneCounters {
    std::uint64_t chunks_sent = 0;       ///< acknowledged by the broker
    std::uint64_t chunk_bytes_sent = 0;  ///< their image bytes (headers not counted)
    std::uint64_t images_sent = 0;       ///< files whose last queued chunk was acknowledged
    std::uint64_t chunks_failed = 0;     ///< dropped: file gone or unreadable, or lane full
};

class ImageLane {
  public:
    struct Hooks {
        std::function<void(const std::string& error)> on_error;
        /// The file has chunks waiting (true) or no longer (false): retention keeps it.
        std::function<void(const std::string& file, bool pending)> on_file;
    };

    /// Opens the journal (throws std::runtime_error naming it, as OutboxStore does) and
    /// takes back the records it holds, oldest first.
    ImageLane(boost::asio::io_context& io, MqttLink& link, ImageLaneSettings settings, Hooks hooks);
    ImageLane(const ImageLane&) = delete;
    ImageLane& operator=(const ImageLane&) = delete;

    /// mode = full: every chunk of a file just saved, of `bytes`, hashed on the worker.
    void queue_saved(const std::string& file, std::uint64_t bytes, const std::string& sha256);
    /// A `fetch`: opens the file beneath the root, hashes it, queues the chunks asked for.
    /// Empty on success; else why not (no such file, a symbolic link, unreadable).
    std::string fetch(const op::Fetch& request);
    /// Publishes the next chunk if connected, none is in flight and the rate allows.
    void pump();
    /// Link outcomes: true when `publish_id` was one of the lane's chunks. The caller pumps
    /// afterwards (queue_saved and fetch do not pump either): it decides whether CamEvents
    /// wait, so the lane never goes ahead of them.
    bool on_delivered(std::uint64_t publish_id);
    bool on_failed(std::uint64_t publish_id, const std::string& reason);
    void on_disconnected();
    /// SIGHUP: the chunk size of files queued from now on, and the rate cap.
    void set_limits(std::uint64_t chunk_bytes, std::uint64_t bytes_per_second);

    std::size_t backlog() const { return outbox_.size(); }  ///< chunks waiting or in flight
    const ImageLaneCounters& counters() const { return counters_; }

  private:
    void restore();
    void queue(const std::vector<ChunkRecord>& records);
    bool send(const OutboxMessage& msg);
    void settle(std::uint64_t seq, bool delivered);
    void forget_evicted();
    void journal_result(const std::string& error);
    void track(const std::string& file, int delta);
    void arm_pacer();

    boost::asio::io_context& io_;
    MqttLink& link_;
    ImageLaneSettings s_;
    Hooks hooks_;
    Outbox outbox_;
    std::unique_ptr<OutboxStore> store_;
    RatePacer pacer_;
    std::unordered_map<std::uint64_t, std::uint64_t> seq_by_publish_id_;
    std::unordered_map<std::uint64_t, ChunkRecord> record_by_seq_;
    std::unordered_map<std::string, int> pending_by_file_;
    ImageLaneCounters counters_;
    boost::asio::steady_timer pace_timer_;
    bool pace_armed_ = false;
    boost::asio::steady_timer retry_timer_;
};

}  // namespace fg
