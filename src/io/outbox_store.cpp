#include "io/outbox_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace fg {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFileName = "outbox.journal";

std::uint32_t crc32(const std::string& a, const std::string& b) {
    static const auto table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k)
                c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xFFFFFFFFU;
    for (const std::string* s : {&a, &b}) {
        for (const unsigned char ch : *s)
            c = table[(c ^ ch) & 0xFFU] ^ (c >> 8);
    }
    return c ^ 0xFFFFFFFFU;
}

std::string errno_text(int err) {
    return std::error_code(err, std::generic_category()).message();
}

std::string write_all(int fd, const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno_text(errno);
        }
        done += static_cast<std::size_t>(n);
    }
    return {};
}

std::string sync_dir(const fs::path& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return errno_text(errno);
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    return rc == 0 ? std::string() : errno_text(err);
}

// Splits "A 1 2 3 ff" into words; false when the line has other than `n` words.
bool words(std::string_view line, std::size_t n, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t pos = 0;
    while (pos <= line.size()) {
        const std::size_t sp = std::min(line.find(' ', pos), line.size());
        out.push_back(line.substr(pos, sp - pos));
        pos = sp + 1;
    }
    return out.size() == n;
}

template <typename Int>
bool to_int(std::string_view s, Int& v, int base = 10) {
    const auto* end = s.data() + s.size();
    auto [p, ec] = std::from_chars(s.data(), end, v, base);
    return ec == std::errc() && p == end && !s.empty();
}

// One record at `pos`; returns the position after it, or npos when torn/bad.
std::size_t parse_record(const std::string& text, std::size_t pos,
                         std::map<std::uint64_t, OutboxMessage>& live, std::uint64_t& next_seq) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) return std::string::npos;
    const std::string_view line(text.data() + pos, nl - pos);
    std::vector<std::string_view> w;
    std::uint64_t seq = 0;
    if (line.starts_with("N ") && words(line, 2, w) && to_int(w[1], seq)) {
        next_seq = std::max(next_seq, seq);
        return nl + 1;
    }
    if (line.starts_with("D ") && words(line, 2, w) && to_int(w[1], seq)) {
        live.erase(seq);
        return nl + 1;
    }
    std::size_t topic_len = 0;
    std::size_t payload_len = 0;
    std::uint32_t crc = 0;
    if (!line.starts_with("A ") || !words(line, 5, w) || !to_int(w[1], seq) ||
        !to_int(w[2], topic_len) || !to_int(w[3], payload_len) || !to_int(w[4], crc, 16)) {
        return std::string::npos;
    }
    const std::size_t body = nl + 1;
    if (text.size() - body < topic_len + payload_len + 1) return std::string::npos;
    if (text[body + topic_len + payload_len] != '\n') return std::string::npos;
    OutboxMessage m{seq, text.substr(body, topic_len), text.substr(body + topic_len, payload_len)};
    if (crc32(m.topic, m.payload) != crc) return std::string::npos;
    next_seq = std::max(next_seq, seq + 1);
    live[seq] = std::move(m);
    return body + topic_len + payload_len + 1;
}

}  // namespace

OutboxStore::Recovered parse_outbox_journal(const std::string& text) {
    std::map<std::uint64_t, OutboxMessage> live;
    OutboxStore::Recovered r;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t next = parse_record(text, pos, live, r.next_seq);
        if (next == std::string::npos) break;
        pos = next;
    }
    r.torn_bytes = text.size() - pos;
    for (auto& [seq, msg] : live)
        r.messages.push_back(std::move(msg));
    return r;
}

std::string outbox_journal_record(const OutboxMessage& m) {
    char crc[9];
    std::snprintf(crc, sizeof crc, "%08x", crc32(m.topic, m.payload));
    std::string rec = "A " + std::to_string(m.seq) + " " + std::to_string(m.topic.size()) + " " +
                      std::to_string(m.payload.size()) + " " + crc + "\n";
    rec += m.topic;
    rec += m.payload;
    rec += '\n';
    return rec;
}

OutboxStore::OutboxStore(fs::path dir, std::size_t compact_after)
    : dir_(std::move(dir)), path_(dir_ / kFileName), compact_after_(compact_after) {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("outbox folder " + dir_.string() + ": " + ec.message());
    if (fs::exists(path_)) {
        std::ifstream in(path_, std::ios::binary);
        if (!in) throw std::runtime_error("outbox journal " + path_.string() + ": cannot be read");
        std::ostringstream text;
        text << in.rdbuf();
        recovered_ = parse_outbox_journal(text.str());
    }
    if (auto err = compact(recovered_.messages, recovered_.next_seq); !err.empty()) {
        throw std::runtime_error("outbox journal " + path_.string() + ": " + err);
    }
}

OutboxStore::~OutboxStore() {
    if (fd_ >= 0) ::close(fd_);
}

std::string OutboxStore::open_for_append() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    return fd_ < 0 ? "open: " + errno_text(errno) : std::string();
}

std::string OutboxStore::write_record(const std::string& record, bool sync) {
    if (fd_ < 0) {
        if (auto err = open_for_append(); !err.empty()) return err;
    }
    if (auto err = write_all(fd_, record); !err.empty())
        return "write " + path_.string() + ": " + err;
    if (sync && ::fdatasync(fd_) != 0)
        return "fdatasync " + path_.string() + ": " + errno_text(errno);
    return {};
}

std::string OutboxStore::append(const OutboxMessage& msg) {
    auto err = write_record(outbox_journal_record(msg), true);
    if (err.empty()) ++live_;
    return err;
}

std::string OutboxStore::remove(std::uint64_t seq) {
    auto err = write_record("D " + std::to_string(seq) + "\n", false);
    if (live_ > 0) --live_;
    ++dead_;
    return err;
}

bool OutboxStore::wants_compaction() const {
    return dead_ >= compact_after_ && dead_ >= live_;
}

std::string OutboxStore::compact(const std::vector<OutboxMessage>& live, std::uint64_t next_seq) {
    const fs::path tmp = dir_ / (std::string(kFileName) + ".tmp");
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) return "create " + tmp.string() + ": " + errno_text(errno);
    std::string text = "N " + std::to_string(next_seq) + "\n";
    for (const auto& m : live)
        text += outbox_journal_record(m);
    std::string err = write_all(fd, text);
    if (err.empty() && ::fsync(fd) != 0) err = errno_text(errno);
    ::close(fd);
    if (err.empty() && ::rename(tmp.c_str(), path_.c_str()) != 0) err = errno_text(errno);
    if (err.empty()) err = sync_dir(dir_);
    if (!err.empty()) return "compacting into " + tmp.string() + ": " + err;
    live_ = live.size();
    dead_ = 0;
    return open_for_append();
}

}  // namespace fg
