#pragma once
// The durable side of the Outbox: an append-only journal file, fsynced
// before a CamEvent is published, compacted when mostly acknowledged.
//
// File `<dir>/outbox.journal`, records one after another:
//
//   N <next_seq>\n                                    the next sequence number
//   A <seq> <topic_len> <payload_len> <crc32>\n<topic><payload>\n   a message
//   D <seq>\n                                         seq was acknowledged/dropped
//
// crc32 (hex, IEEE) covers topic + payload. Reading stops at the first record
// that is incomplete or does not check out (a crash mid-write leaves a torn
// last record); what came before is kept and the file is rewritten clean.
//
// Durability: `append` is written and fdatasync'ed before it returns;
// `remove` is only written (a removal lost with the power means the message
// is sent once more, which the ground station drops by its id).
//
// Threads: not thread-safe; the daemon uses it on the control thread only.
// Errors: the constructor throws std::runtime_error naming the file; append,
// remove and compact return an error text (empty = success) so a full disk
// is a Status error, not a crash.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/outbox.hpp"

namespace fg {

class OutboxStore {
  public:
    struct Recovered {
        std::uint64_t next_seq = 1;
        std::vector<OutboxMessage> messages;  ///< oldest first
        std::size_t torn_bytes = 0;           ///< ignored at the end of the file
    };

    /// Creates `dir` if needed, reads the journal and rewrites it compacted.
    /// Compaction is wanted once `compact_after` records are dead and they
    /// outnumber the live ones.
    explicit OutboxStore(std::filesystem::path dir, std::size_t compact_after = 1024);
    ~OutboxStore();
    OutboxStore(const OutboxStore&) = delete;
    OutboxStore& operator=(const OutboxStore&) = delete;

    /// What the journal held when opened.
    const Recovered& recovered() const { return recovered_; }
    /// Appends the message and waits until it is on disk.
    std::string append(const OutboxMessage& msg);
    /// Records that seq is gone (acknowledged or dropped).
    std::string remove(std::uint64_t seq);
    /// True once the removed records outweigh the live ones (and are many).
    bool wants_compaction() const;
    /// Rewrites the journal holding exactly `live` (temp file, fsync, rename).
    std::string compact(const std::vector<OutboxMessage>& live, std::uint64_t next_seq);

    const std::filesystem::path& path() const { return path_; }
    std::size_t live() const { return live_; }

  private:
    std::string open_for_append();
    std::string write_record(const std::string& record, bool sync);

    std::filesystem::path dir_;
    std::filesystem::path path_;
    int fd_ = -1;
    Recovered recovered_;
    std::size_t live_ = 0;
    std::size_t dead_ = 0;
    std::size_t compact_after_;
};

/// Parses journal text (exposed for tests and the fuzz target); never throws.
OutboxStore::Recovered parse_outbox_journal(const std::string& text);
/// The record `A ...` for msg, as appended to the journal.
std::string outbox_journal_record(const OutboxMessage& msg);

}  // namespace fg
