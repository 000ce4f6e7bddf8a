#pragma once
// A chunk of a saved image waiting to be sent ([delivery] mode = full, and `fetch`):
// the image lane's journal record (app/image_lane.hpp). It names the chunk, it does not
// carry its bytes: the file on disk is the source, read when the chunk is sent, so the
// journal stays small (about 200 bytes a chunk) however large the images are.
//
//   {"file":"RGB/1765572000123.jxl","index":2,"count":7,"chunk_bytes":262144,
//    "bytes":1812345,"sha256":"<64 lowercase hex>"}
//
// The layout (count, chunk_bytes, bytes, sha256) is fixed when the file is queued, so a
// resend after a restart or a change of chunk_kb sends exactly the chunk the station
// may already hold part of. Pure: no I/O.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/image_chunk.hpp"

namespace fg {

struct ChunkRecord {
    std::string file;  ///< `<camera>/<ms>.jxl` under the storage root
    std::uint32_t index = 0;
    std::uint32_t count = 1;
    std::uint64_t chunk_bytes = 1;  ///< every chunk's size but the last's
    std::uint64_t bytes = 0;        ///< the file's size when it was queued
    std::string sha256;             ///< of the whole file, 64 lowercase hex digits
    bool operator==(const ChunkRecord&) const = default;
};

std::string encode_chunk_record(const ChunkRecord& r);
/// nullopt when the text is not a record this version wrote (the lane drops it, counted).
std::optional<ChunkRecord> parse_chunk_record(std::string_view text);

/// The records of `indices` of a file (every index when empty), ascending, duplicates and
/// indices past the layout left out.
std::vector<ChunkRecord> chunk_records(const std::string& file, std::uint64_t bytes,
                                       std::uint64_t chunk_bytes, const std::string& sha256,
                                       const std::vector<std::uint32_t>& indices = {});

/// The header of the chunk a record names, for the tower `tower`.
ChunkHeader chunk_header(const ChunkRecord& r, const std::string& tower);

}  // namespace fg
