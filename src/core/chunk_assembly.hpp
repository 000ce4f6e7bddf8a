#pragma once
// One image reassembled from its chunks (core/image_chunk.hpp) on the station's side
// (firegimbal-ingest, issue 14). Chunks come in any order, some twice (a resend after an
// outage, a `fetch`); the file is complete when every index of its layout arrived, and
// it is accepted only when its chunks tile it exactly (each at the end of the one
// before) and its SHA-256 matches the header's.
//
// The layout (count, bytes, sha256) is the first chunk's. A chunk with another layout
// starts the file over with the new one (the tower's chunk_kb changed between a send
// and a resend): the chunks held so far are dropped and counted as restarts. A file
// that does not assemble (assemble().error) is dropped by the caller and fetched again.
// Pure: no I/O; the caller writes the file and asks the tower for what is missing.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/image_chunk.hpp"

namespace fg {

class ChunkAssembly {
  public:
    enum class Took { Added, Duplicate, Restarted };

    explicit ChunkAssembly(const ChunkHeader& first);

    /// Keeps a copy of the chunk's bytes (a duplicate index keeps the first copy).
    Took take(const ImageChunk& chunk);
    bool complete() const { return chunks_.size() == layout_.count; }
    /// The indices not received yet, ascending (what a `fetch` with "chunks" asks for).
    std::vector<std::uint32_t> missing() const;
    /// Bytes held in memory.
    std::uint64_t held_bytes() const { return held_; }
    std::uint32_t restarts() const { return restarts_; }
    const ChunkHeader& layout() const { return layout_; }

    struct File {
        std::string bytes;
        std::string error;  ///< empty: the file tiles exactly and its hash matches
    };
    /// The file, once complete(); else an error naming what is missing.
    File assemble() const;

  private:
    ChunkHeader layout_;  ///< the first chunk's header (its index and offset unused)
    struct Piece {
        std::uint64_t offset;
        std::string data;
    };
    std::map<std::uint32_t, Piece> chunks_;
    std::uint64_t held_ = 0;
    std::uint32_t restarts_ = 0;
};

}  // namespace fg
