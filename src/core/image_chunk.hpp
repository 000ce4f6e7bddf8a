#pragma once
// One chunk of a saved image on `GGS/FWT/<tower>/Image/<camera>` (issue 14's `full`
// delivery and `fetch`; docs/delivery.md): a JSON header line, '\n', then the chunk's
// bytes, so a station needs no MQTT 5 user properties to read it.
//
//   {"id":"T01/RGB/1765572000123.jxl","index":2,"count":4,"offset":524288,
//    "bytes":812345,"sha256":"<64 lowercase hex digits>"}\n<the bytes of chunk 2>
//
// id      the CamEvent's id, `<tower>/<camera>/<ms>.jxl` (names as in the config:
//         [A-Za-z0-9_-], tower 1-32, camera 1-16 characters; ms 1-19 digits), so a
//         station can place the file without trusting any path in it
// index   0-based; count >= 1 chunks of the file (an empty file is one empty chunk)
// offset  where the chunk's bytes go in the file; bytes is the file's size
// sha256  of the whole file
// Unknown header fields are ignored (a later version may add some); every field above
// is required. Chunks of one file are `chunk_bytes` long except the last (chunk_span).
// Pure: no I/O.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "core/time.hpp"

namespace fg {

/// Longest header line parse_chunk reads before the '\n'.
inline constexpr std::size_t kMaxChunkHeaderBytes = 1024;
/// Most chunks of one file (4 GiB at the smallest chunk_kb of 4).
inline constexpr std::uint32_t kMaxChunkCount = 1u << 20;

/// A CamEvent id split into its parts.
struct ImageId {
    std::string tower;
    std::string camera;
    UnixMs ms = 0;

    /// "<camera>/<ms>.jxl": the file under the storage root.
    std::string file() const;
    std::string text() const;  ///< "<tower>/<camera>/<ms>.jxl"
    bool operator==(const ImageId&) const = default;
};

/// The id's parts, or nullopt when it is not `<tower>/<camera>/<ms>.jxl` with valid names.
std::optional<ImageId> parse_image_id(std::string_view id);
/// A saved image's path under the storage root, `<camera>/<ms>.jxl` (tower left empty), or
/// nullopt: what a `fetch` may name, so no path of it can leave the root.
std::optional<ImageId> parse_stored_file(std::string_view file);

struct ChunkHeader {
    std::string id;
    std::uint32_t index = 0;
    std::uint32_t count = 1;
    std::uint64_t offset = 0;
    std::uint64_t bytes = 0;
    std::string sha256;
    bool operator==(const ChunkHeader&) const = default;
};

struct ImageChunk {
    ChunkHeader header;
    std::string_view data;  ///< into the parsed payload
};

/// Where chunk `index` of a file of `bytes` lies when cut every `chunk_bytes`.
struct ChunkSpan {
    std::uint64_t offset = 0;
    std::uint64_t size = 0;
};
/// How many chunks a file of `bytes` has (at least 1). chunk_bytes must be > 0.
std::uint32_t chunk_count(std::uint64_t bytes, std::uint64_t chunk_bytes);
ChunkSpan chunk_span(std::uint32_t index, std::uint64_t bytes, std::uint64_t chunk_bytes);

/// The payload: the header line and `data`.
std::string encode_chunk(const ChunkHeader& header, std::string_view data);

/// The chunk, or why the payload is not one (naming the field and what is allowed).
std::variant<ImageChunk, std::string> parse_chunk(std::string_view payload);

}  // namespace fg
