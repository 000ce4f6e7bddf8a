#pragma once
// The durable side of the Outbox: an append-only journal file, fsynced
// before a CamEvent is published, compacted when mostly acknowledged.
//
// File `<dir>/outbox.journal`; the record format, and how damage is skipped,
// is in core/outbox_journal_codec.hpp. Opening reads what is readable, skips
// damaged stretches (counted in recovered()), and rewrites the file clean.
//
// Durability: `append` is written and fdatasync'ed before it returns;
// `remove` is only written (a removal lost with the power means the message
// is sent once more, which the ground station drops by its id). A failed
// append or removal (disk full, I/O error) is cut off again (ftruncate back
// to the last good record), so later records never land behind a partial
// one; if even that fails, it is retried before the next write, and nothing
// is written until it works.
//
// Compaction writes the live records to `outbox.journal.tmp`, fsyncs, renames
// it over the journal and fsyncs the folder (io/posix_file.hpp). A failed one
// leaves no temp file and is not retried until another `compact_after`
// records were removed (a full disk is not hammered on every ack).
//
// Threads: not thread-safe; the daemon uses it on the control thread only.
// Start-up on a full disk (issue 10): a compaction that cannot be written keeps
// the old journal as it is and appends to it (its records are all still valid;
// it is compacted later like any other), so the daemon starts and says why in
// startup_error(). Without even a folder or a file, appends fail with their
// error (Status) and the CamEvents live in memory until the disk has room.
//
// Errors: the constructor throws std::runtime_error naming the file (a folder
// that cannot be created for any reason but a full disk); append,
// remove and compact return an error text (empty = success) so a full disk
// is a Status error, not a crash.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/outbox.hpp"
#include "core/outbox_journal_codec.hpp"
#include "io/posix_file.hpp"
#include "io/unique_fd.hpp"

namespace fg {

class OutboxStore {
  public:
    using Recovered = JournalContents;

    /// Creates `dir` if needed, reads the journal and rewrites it compacted. On a full disk
    /// neither failure throws (see startup_error()); other folder errors do.
    /// Compaction is wanted once `compact_after` records are dead and they
    /// outnumber the live ones. `ops`: the system calls (tests inject failures).
    explicit OutboxStore(std::filesystem::path dir, std::size_t compact_after = 1024,
                         FileOps ops = FileOps::system());
    OutboxStore(const OutboxStore&) = delete;
    OutboxStore& operator=(const OutboxStore&) = delete;

    /// What the journal held when opened (messages, damage skipped).
    const Recovered& recovered() const { return recovered_; }
    /// Appends the message and waits until it is on disk.
    std::string append(const OutboxMessage& msg);
    /// The same, and records that it announces camera's file of unix_ms (see announced()).
    std::string append(const OutboxMessage& msg, const std::string& camera, UnixMs unix_ms);
    /// Appends several messages in one write and one sync (a file's chunk records).
    std::string append_all(const std::vector<OutboxMessage>& msgs);
    /// Records that camera's files up to unix_ms need no CamEvent (a start-up baseline).
    std::string note_announced(const std::string& camera, UnixMs unix_ms);
    /// Camera -> newest file timestamp whose CamEvent was journaled.
    const std::map<std::string, UnixMs>& announced() const { return announced_; }
    /// Records that seq is gone (acknowledged or dropped).
    std::string remove(std::uint64_t seq);
    /// True once the removed records outweigh the live ones (and are many).
    bool wants_compaction() const;
    /// Rewrites the journal holding exactly `live` (temp file, fsync, rename).
    std::string compact(const std::vector<OutboxMessage>& live, std::uint64_t next_seq);
    /// The open journal is no longer the file at path() (deleted with its folder, or its
    /// filesystem replaced): what is appended now would be lost at the next start.
    bool lost() const { return fd_.valid() && !still_at_path(fd_.get(), path_); }
    /// After lost(): creates the folder again and writes `live` there (as compact()).
    std::string rewrite(const std::vector<OutboxMessage>& live, std::uint64_t next_seq);

    /// Why opening could not compact the journal, or not even create its folder (a full
    /// disk): the daemon still starts, appending to the old journal or, failing that,
    /// keeping CamEvents in memory while every append reports its error. Empty: none.
    const std::string& startup_error() const { return degraded_; }

    const std::filesystem::path& path() const { return path_; }
    std::size_t live() const { return live_; }

  private:
    std::string open_for_append();
    std::string write_record(const std::string& record, bool sync);
    void remember(const std::string& camera, UnixMs unix_ms);

    FileOps ops_;
    std::filesystem::path dir_;
    std::filesystem::path path_;
    UniqueFd fd_;
    off_t good_size_ = 0;          ///< the journal's length up to its last complete record
    bool needs_truncate_ = false;  ///< a failed write could not be cut off yet
    Recovered recovered_;
    std::map<std::string, UnixMs> announced_;
    std::size_t live_ = 0;
    std::size_t dead_ = 0;
    std::size_t compact_after_;
    std::size_t retry_compaction_at_ = 0;  ///< dead_ count before a failed compaction is retried
    std::string degraded_;                 ///< startup_error()
};

}  // namespace fg
