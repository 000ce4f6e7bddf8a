#include "io/outbox_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fg {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFileName = "outbox.journal";

std::string read_journal(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("outbox journal " + path.string() + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

OutboxStore::OutboxStore(fs::path dir, std::size_t compact_after, FileOps ops)
    : ops_(std::move(ops)),
      dir_(std::move(dir)),
      path_(dir_ / kFileName),
      compact_after_(compact_after) {
    if (auto [err, warning] = create_folders(ops_, dir_); !err.empty()) {
        std::error_code ec;
        fs::create_directories(dir_, ec);
        if (ec != std::errc::no_space_on_device)
            throw std::runtime_error("outbox folder " + dir_.string() + ": " + err);
        degraded_ = "outbox folder " + dir_.string() + ": " + err;  // retried on each append
        return;
    }
    std::error_code ec;
    if (fs::exists(path_, ec)) recovered_ = parse_outbox_journal(read_journal(path_));
    announced_ = recovered_.announced;
    live_ = recovered_.messages.size();
    if (auto err = compact(recovered_.messages, recovered_.next_seq); !err.empty()) {
        // A full disk must not stop the start (issue 10): the journal read above is still
        // valid as it is, so keep it and append to it; it is compacted once there is room.
        degraded_ = "outbox journal " + path_.string() + ": " + err + "; kept uncompacted";
        if (auto open_err = open_for_append(); !open_err.empty()) degraded_ += "; " + open_err;
    }
}

std::string OutboxStore::open_for_append() {
    if (auto [err, warning] = create_folders(ops_, dir_); !err.empty()) return err;
    // O_CREAT: after a start on a full disk there may be no journal yet.
    fd_.reset(::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0600));
    if (!fd_.valid()) return "open " + path_.string() + ": " + errno_text(errno);
    struct stat st {};
    if (::fstat(fd_.get(), &st) != 0) {
        const int err = errno;
        fd_.reset();
        return "stat " + path_.string() + ": " + errno_text(err);
    }
    good_size_ = st.st_size;
    needs_truncate_ = false;
    return {};
}

// A failed write may have left part of the record: cut the file back to the
// last complete record, so the next append does not land behind garbage.
std::string OutboxStore::write_record(const std::string& record, bool sync) {
    if (!fd_.valid()) {
        if (auto err = open_for_append(); !err.empty()) return err;
    }
    if (needs_truncate_) {
        if (::ftruncate(fd_.get(), good_size_) != 0) {
            return "truncate " + path_.string() + " back to its last good record (" +
                   std::to_string(good_size_) + " bytes): " + errno_text(errno) +
                   "; nothing more is written until it works";
        }
        needs_truncate_ = false;
    }
    const char* step = "write";
    int err = write_all(ops_, fd_.get(), record);
    if (err == 0 && sync && ops_.fdatasync(fd_.get()) != 0) {
        step = "fdatasync";
        err = errno;
    }
    if (err == 0) {
        good_size_ += static_cast<off_t>(record.size());
        return {};
    }
    std::string text = std::string(step) + " " + path_.string() + ": " + errno_text(err) +
                       " (record not journaled)";
    if (::ftruncate(fd_.get(), good_size_) != 0) {
        needs_truncate_ = true;
        text += "; cutting it off failed too (" + errno_text(errno) + "), retried before the next";
    }
    return text;
}

void OutboxStore::remember(const std::string& camera, UnixMs unix_ms) {
    const auto it = announced_.find(camera);
    if (it == announced_.end() || it->second < unix_ms) announced_[camera] = unix_ms;
}

std::string OutboxStore::append(const OutboxMessage& msg) {
    auto err = write_record(journal_message_record(msg), true);
    if (err.empty()) ++live_;
    return err;
}

std::string OutboxStore::append(const OutboxMessage& msg, const std::string& camera,
                                UnixMs unix_ms) {
    // One write: the message and its camera's watermark land (or are cut off) together.
    auto err =
        write_record(journal_message_record(msg) + journal_announced_record(camera, unix_ms), true);
    if (!err.empty()) return err;
    ++live_;
    remember(camera, unix_ms);
    return {};
}

std::string OutboxStore::append_all(const std::vector<OutboxMessage>& msgs) {
    std::string records;
    for (const auto& m : msgs)
        records += journal_message_record(m);
    auto err = write_record(records, true);  // one write, one sync: all land or none
    if (err.empty()) live_ += msgs.size();
    return err;
}

std::string OutboxStore::note_announced(const std::string& camera, UnixMs unix_ms) {
    const std::string record = journal_announced_record(camera, unix_ms);
    if (record.empty()) return "camera name '" + camera + "' cannot be stored in the journal";
    auto err = write_record(record, true);
    if (err.empty()) remember(camera, unix_ms);
    return err;
}

std::string OutboxStore::remove(std::uint64_t seq) {
    auto err = write_record(journal_removal_record(seq), false);
    if (live_ > 0) --live_;
    ++dead_;
    return err;
}

bool OutboxStore::wants_compaction() const {
    return dead_ >= compact_after_ && dead_ >= live_ && dead_ >= retry_compaction_at_;
}

std::string OutboxStore::rewrite(const std::vector<OutboxMessage>& live, std::uint64_t next_seq) {
    if (auto [err, warning] = create_folders(ops_, dir_); !err.empty())
        return "outbox folder " + dir_.string() + ": " + err;
    return compact(live, next_seq);
}

std::string OutboxStore::compact(const std::vector<OutboxMessage>& live, std::uint64_t next_seq) {
    std::string text = journal_next_seq_record(next_seq);
    for (const auto& [camera, unix_ms] : announced_)
        text += journal_announced_record(camera, unix_ms);
    for (const auto& m : live)
        text += journal_message_record(m);
    const auto bytes = std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
    const WriteOutcome out =
        write_file_durably(DurableTarget{path_, true, false, 0600}, bytes, ops_);
    if (!out.ok()) {
        // Back off: a full disk fails again at once; retry after compact_after more removals.
        retry_compaction_at_ = dead_ + compact_after_;
        return "compacting " + path_.string() + ": " + out.error;
    }
    live_ = live.size();
    dead_ = 0;
    retry_compaction_at_ = 0;
    return open_for_append();
}

}  // namespace fg
