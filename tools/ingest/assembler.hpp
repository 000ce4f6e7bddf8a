#pragma once
// Turns a claimed staging folder into the archived image: reads the layout and every
// chunk, checks that they tile the file and that its SHA-256 matches (core/chunk_assembly),
// and writes <archive>/<tower>/<camera>/<ms>.jxl atomically (temp, fsync, rename without
// replacing, folder fsync: io/atomic_writer), so a reader of the archive never sees a
// partial image and a second writer of the same id finds it there (a duplicate).
//
// Threads: a free function; the message callback or the scan thread runs it.

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/image_chunk.hpp"

namespace fg::ingest {

struct Assembled {
    enum class Outcome {
        Archived,   ///< written; bytes is its size
        Duplicate,  ///< the archive already had it
        BadFile,    ///< the chunks do not tile or the hash differs: fetch it again
        Failed,     ///< could not be read or written (disk full...): try again later
    };
    Outcome outcome = Outcome::Archived;
    std::uint64_t bytes = 0;
    std::string error;
};

Assembled assemble_claim(const std::filesystem::path& claim_dir, const ImageId& id,
                         const std::filesystem::path& final_path);

}  // namespace fg::ingest
