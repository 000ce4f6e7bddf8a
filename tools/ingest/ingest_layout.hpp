#pragma once
// firegimbal-ingest's names on disk (docs/ingest.md "The staging area"): where a file
// is archived, where its chunks wait, and the marker files that make the staging area
// the journal several workers share. Pure: names only; tools/ingest does the I/O.
//
//   <archive>/<tower>/<camera>/<ms>.jxl                the archived image
//   <archive>/.ingest/<tower>/<camera>/<ms>/           one file being staged:
//       layout                                         {"count","bytes","sha256"}
//       <index>_<offset>.chunk                         one chunk's bytes each
//       expected                                       the CamEvent was seen ({"seen_ms"})
//       fetch-<n>                                      fetch attempt n was sent ({"sent_ms"})
//   <archive>/.ingest/<tower>/<camera>/<ms>.claim.<t>  claimed at Unix ms t for assembly
//   <archive>/.ingest/.failed/<tower>/<camera>/<ms>/    given up (fetch attempts exhausted)
//   <archive>/.ingest/.clients/<client id>/           its lock: one process per client id
//   <archive>/.ingest/.cursors/<tower>                 caught up to ({"until_ms"}, catch_up.hpp)

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/image_chunk.hpp"
#include "core/time.hpp"

namespace fg::ingest {

inline constexpr std::string_view kStagingDir = ".ingest";
inline constexpr std::string_view kFailedDir = ".failed";  // never a tower name
inline constexpr std::string_view kClientsDir = ".clients";
inline constexpr std::string_view kCursorsDir = ".cursors";
inline constexpr std::string_view kLayoutFile = "layout";
inline constexpr std::string_view kExpectedFile = "expected";

/// "<tower>/<camera>/<ms>.jxl", relative to the archive.
std::string archive_path(const ImageId& id);
/// ".ingest/<tower>/<camera>/<ms>", relative to the archive.
std::string staging_path(const ImageId& id);
/// ".ingest/.failed/<tower>/<camera>/<ms>", relative to the archive.
std::string failed_path(const ImageId& id);

/// ".ingest/.cursors/<tower>", relative to the archive.
std::string cursor_path(const std::string& tower);

/// "<index>_<offset>.chunk"
std::string chunk_file_name(std::uint32_t index, std::uint64_t offset);
struct ChunkFileName {
    std::uint32_t index = 0;
    std::uint64_t offset = 0;
};
/// The index and offset of a chunk file's name; nullopt for any other name (a temp file).
std::optional<ChunkFileName> parse_chunk_file_name(std::string_view name);

/// "fetch-<n>", n >= 1.
std::string fetch_mark_name(std::uint32_t attempt);
std::optional<std::uint32_t> parse_fetch_mark_name(std::string_view name);

/// "<ms>.claim.<at>"
std::string claim_name(UnixMs ms, UnixMs at);
struct ClaimName {
    UnixMs ms = 0;
    UnixMs at = 0;
};
std::optional<ClaimName> parse_claim_name(std::string_view name);
/// A staging folder's name "<ms>" (1-19 digits), or nullopt.
std::optional<UnixMs> parse_staging_name(std::string_view name);

/// The layout file's text for a chunk's header, and back (nullopt when damaged).
std::string layout_text(const ChunkHeader& h);
std::optional<ChunkHeader> parse_layout(std::string_view text, const std::string& id);
/// Whether two chunks belong to the same cut of the same file.
bool same_layout(const ChunkHeader& a, const ChunkHeader& b);

/// The marker files' text: {"seen_ms":t} / {"sent_ms":t}; parse returns nullopt if damaged.
std::string time_mark_text(std::string_view key, UnixMs t);
std::optional<UnixMs> parse_time_mark(std::string_view text, std::string_view key);

}  // namespace fg::ingest
