#include "core/outbox_journal_codec.hpp"

#include <algorithm>
#include <boost/crc.hpp>
#include <charconv>
#include <cstdio>
#include <optional>

namespace fg {

namespace {

// N, D and M lines are short; an `A` header is at most kMaxHeaderLine. A line
// longer than this is damage, so a search for its end never runs far.
constexpr std::size_t kMaxLine = 512;
constexpr std::size_t kMaxCameraName = 256;

// Splits "A 1 2 3 ff" into words; false when the line has other than `n` words.
bool words(std::string_view line, std::size_t n, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t pos = 0;
    while (pos <= line.size() && out.size() <= n) {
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

/// The line starting at pos (without '\n'), or nullopt when no '\n' ends it in time.
std::optional<std::string_view> line_at(std::string_view text, std::size_t pos, std::size_t max) {
    const std::size_t nl = text.substr(pos, max + 1).find('\n');
    if (nl == std::string_view::npos) return std::nullopt;
    return text.substr(pos, nl);
}

struct MessageRecord {
    OutboxMessage msg;
    std::size_t end = 0;  ///< position after the record
};

/// An `A` record at pos that is complete and checks out; no side effects.
std::optional<MessageRecord> message_at(std::string_view text, std::size_t pos) {
    const auto line = line_at(text, pos, kMaxHeaderLine);
    std::vector<std::string_view> w;
    std::uint64_t seq = 0;
    std::size_t topic_len = 0;
    std::size_t payload_len = 0;
    std::uint32_t crc = 0;
    if (!line || !line->starts_with("A ") || !words(*line, 5, w) || !to_int(w[1], seq) ||
        !to_int(w[2], topic_len) || !to_int(w[3], payload_len) || !to_int(w[4], crc, 16)) {
        return std::nullopt;
    }
    const std::size_t body = pos + line->size() + 1;
    // Each length against what is left, so no sum can wrap.
    const std::size_t left = text.size() - body;
    if (topic_len > left || payload_len > left - topic_len || left - topic_len - payload_len < 1)
        return std::nullopt;
    if (text[body + topic_len + payload_len] != '\n') return std::nullopt;
    const std::string_view topic = text.substr(body, topic_len);
    const std::string_view payload = text.substr(body + topic_len, payload_len);
    if (journal_crc32(topic, payload) != crc) return std::nullopt;
    return MessageRecord{{seq, std::string(topic), std::string(payload)},
                         body + topic_len + payload_len + 1};
}

struct Reader {
    std::map<std::uint64_t, OutboxMessage> live;
    JournalContents out;

    /// Applies the record at pos; returns the position after it, or npos when it does not read.
    std::size_t record(std::string_view text, std::size_t pos);
    bool short_record(std::string_view line);
};

bool Reader::short_record(std::string_view line) {
    std::vector<std::string_view> w;
    std::uint64_t seq = 0;
    if (line.starts_with("N ") && words(line, 2, w) && to_int(w[1], seq)) {
        out.next_seq = std::max(out.next_seq, seq);
        return true;
    }
    if (line.starts_with("D ") && words(line, 2, w) && to_int(w[1], seq)) {
        live.erase(seq);
        return true;
    }
    const std::size_t sp = line.find(' ', 2);
    UnixMs ms = 0;
    if (!line.starts_with("M ") || sp == std::string_view::npos || sp + 1 >= line.size() ||
        line.size() - sp - 1 > kMaxCameraName || !to_int(line.substr(2, sp - 2), ms)) {
        return false;
    }
    const std::string camera(line.substr(sp + 1));
    const auto it = out.announced.find(camera);
    if (it == out.announced.end() || it->second < ms) out.announced[camera] = ms;
    return true;
}

std::size_t Reader::record(std::string_view text, std::size_t pos) {
    if (auto m = message_at(text, pos)) {
        out.next_seq = std::max(out.next_seq, m->msg.seq + 1);
        live[m->msg.seq] = std::move(m->msg);
        return m->end;
    }
    const auto line = line_at(text, pos, kMaxLine);
    if (!line || !short_record(*line)) return std::string_view::npos;
    return pos + line->size() + 1;
}

/// The first position after `from` where a valid `A` record starts, or npos.
std::size_t next_message(std::string_view text, std::size_t from) {
    for (std::size_t p = text.find("A ", from); p != std::string_view::npos;
         p = text.find("A ", p + 1)) {
        if (message_at(text, p)) return p;
    }
    return std::string_view::npos;
}

}  // namespace

std::uint32_t journal_crc32(std::string_view a, std::string_view b) {
    boost::crc_32_type crc;
    crc.process_bytes(a.data(), a.size());
    crc.process_bytes(b.data(), b.size());
    return crc.checksum();
}

JournalContents parse_outbox_journal(std::string_view text) {
    Reader r;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t next = r.record(text, pos);
        if (next != std::string_view::npos) {
            pos = next;
            continue;
        }
        const std::size_t resume = next_message(text, pos + 1);
        ++r.out.damaged_stretches;
        if (resume == std::string_view::npos) {
            r.out.torn_bytes = text.size() - pos;
            r.out.damaged_bytes += r.out.torn_bytes;
            break;
        }
        r.out.damaged_bytes += resume - pos;
        pos = resume;
    }
    for (auto& [seq, msg] : r.live)
        r.out.messages.push_back(std::move(msg));
    return std::move(r.out);
}

std::string journal_next_seq_record(std::uint64_t next_seq) {
    return "N " + std::to_string(next_seq) + "\n";
}

std::string journal_message_record(const OutboxMessage& m) {
    char crc[9];
    std::snprintf(crc, sizeof crc, "%08x", journal_crc32(m.topic, m.payload));
    std::string rec = "A " + std::to_string(m.seq) + " " + std::to_string(m.topic.size()) + " " +
                      std::to_string(m.payload.size()) + " " + crc + "\n";
    rec += m.topic;
    rec += m.payload;
    rec += '\n';
    return rec;
}

std::string journal_removal_record(std::uint64_t seq) {
    return "D " + std::to_string(seq) + "\n";
}

std::string journal_announced_record(const std::string& camera, UnixMs unix_ms) {
    if (camera.empty() || camera.size() > kMaxCameraName || camera.find('\n') != std::string::npos)
        return {};
    return "M " + std::to_string(unix_ms) + " " + camera + "\n";
}

}  // namespace fg
