#include "assembler.hpp"

#include <span>

#include "core/chunk_assembly.hpp"
#include "ingest_layout.hpp"
#include "io/atomic_writer.hpp"
#include "staging_area.hpp"

namespace fg::ingest {
namespace {
namespace fs = std::filesystem;
}  // namespace

Assembled assemble_claim(const fs::path& claim_dir, const ImageId& id, const fs::path& final_path) {
    using Outcome = Assembled::Outcome;  // block scope: the sanitizer presets build in unity
    const auto layout_text = read_small_file(claim_dir / kLayoutFile);
    const auto layout = layout_text ? parse_layout(*layout_text, id.text()) : std::nullopt;
    if (!layout)
        return {Outcome::BadFile, 0, id.text() + ": the staged layout is missing or damaged"};
    ChunkAssembly assembly(*layout);
    std::error_code ec;
    for (fs::directory_iterator it(claim_dir, ec), end; !ec && it != end; it.increment(ec)) {
        const auto name = parse_chunk_file_name(it->path().filename().string());
        if (!name || name->index >= layout->count) continue;
        const auto data = read_small_file(it->path());
        if (!data) return {Outcome::Failed, 0, "reading " + it->path().string() + " failed"};
        ChunkHeader h = *layout;
        h.index = name->index;
        h.offset = name->offset;
        assembly.take(ImageChunk{h, *data});
    }
    if (ec) return {Outcome::Failed, 0, "listing " + claim_dir.string() + ": " + ec.message()};
    const ChunkAssembly::File file = assembly.assemble();
    if (!file.error.empty()) return {Outcome::BadFile, 0, file.error};
    const auto bytes =
        std::span(reinterpret_cast<const std::uint8_t*>(file.bytes.data()), file.bytes.size());
    const WriteOutcome out = write_file_atomically(final_path, bytes);
    switch (out.status) {
        case WriteStatus::Ok:
            return {Outcome::Archived, file.bytes.size(), out.warning};
        case WriteStatus::Exists:
            return {Outcome::Duplicate, 0, {}};
        case WriteStatus::Failed:
            break;
    }
    return {Outcome::Failed, 0, out.error};
}

}  // namespace fg::ingest
