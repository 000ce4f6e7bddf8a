#pragma once
// The outbox journal's record format (io/outbox_store.hpp keeps the file).
// Pure: bytes in, records out; no file, clock or logger, so the fuzz target
// and the unit tests reach every corner.
//
//   record                                              meaning
//   N <next_seq>\n                                      the next sequence number
//   A <seq> <topic_len> <payload_len> <crc32>\n<topic><payload>\n   a message
//   D <seq>\n                                           seq was acknowledged/dropped
//   M <unix_ms> <camera>\n                              newest CamEvent announced for camera
//
// Camera names are 1..256 bytes without '\n'. Numbers are decimal, crc32 is
// 8 lowercase hex digits (IEEE 802.3, the zlib/PNG CRC-32) over topic +
// payload. An `A` header line is at most kMaxHeaderLine bytes. `M` records
// (since issue 9) let start-up find the image files whose CamEvent was never
// journaled; older journals have none.
//
// Damage: a record that is incomplete, malformed or fails its checksum is
// skipped, and reading resumes at the next `A` record whose checksum is
// valid (the only self-checking record, so the only safe place to resync).
// Each damaged stretch is counted; the bytes of a damaged stretch at the very
// end (a torn last append) are reported separately as torn_bytes.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/outbox.hpp"
#include "core/time.hpp"

namespace fg {

inline constexpr std::size_t kMaxHeaderLine = 80;

struct JournalContents {
    std::uint64_t next_seq = 1;
    std::vector<OutboxMessage> messages;      ///< live (not removed), oldest first
    std::map<std::string, UnixMs> announced;  ///< camera -> newest timestamp in an `M` record
    std::size_t damaged_stretches = 0;        ///< unreadable stretches skipped (each >= 1 record)
    std::size_t damaged_bytes = 0;            ///< their total size, torn_bytes included
    std::size_t torn_bytes = 0;               ///< the damaged stretch at the end, if any
};

/// Never throws on any input.
JournalContents parse_outbox_journal(std::string_view text);

/// IEEE CRC-32 of a followed by b (what an `A` record carries).
std::uint32_t journal_crc32(std::string_view a, std::string_view b);

std::string journal_next_seq_record(std::uint64_t next_seq);
std::string journal_message_record(const OutboxMessage& msg);
std::string journal_removal_record(std::uint64_t seq);
/// Empty when the camera name cannot be stored (empty, or holds '\n').
std::string journal_announced_record(const std::string& camera, UnixMs unix_ms);

}  // namespace fg
