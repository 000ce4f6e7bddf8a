#include "core/chunk_assembly.hpp"

#include "core/sha256.hpp"

namespace fg {
namespace {

bool same_layout(const ChunkHeader& a, const ChunkHeader& b) {
    return a.id == b.id && a.count == b.count && a.bytes == b.bytes && a.sha256 == b.sha256;
}

}  // namespace

ChunkAssembly::ChunkAssembly(const ChunkHeader& first) : layout_(first) {}

ChunkAssembly::Took ChunkAssembly::take(const ImageChunk& chunk) {
    Took took = Took::Added;
    if (!same_layout(layout_, chunk.header)) {
        layout_ = chunk.header;
        chunks_.clear();
        held_ = 0;
        ++restarts_;
        took = Took::Restarted;
    }
    const auto [at, added] =
        chunks_.try_emplace(chunk.header.index, Piece{chunk.header.offset, std::string()});
    if (!added) return Took::Duplicate;
    at->second.data.assign(chunk.data);
    held_ += chunk.data.size();
    return took;
}

std::vector<std::uint32_t> ChunkAssembly::missing() const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < layout_.count; ++i)
        if (!chunks_.contains(i)) out.push_back(i);
    return out;
}

ChunkAssembly::File ChunkAssembly::assemble() const {
    File f;
    if (!complete()) {
        f.error = layout_.id + ": " + std::to_string(layout_.count - chunks_.size()) + " of " +
                  std::to_string(layout_.count) + " chunks missing";
        return f;
    }
    f.bytes.reserve(held_);
    for (const auto& [index, piece] : chunks_) {
        if (piece.offset != f.bytes.size()) {
            f.error = layout_.id + ": chunk " + std::to_string(index) + " at offset " +
                      std::to_string(piece.offset) + ", expected " +
                      std::to_string(f.bytes.size()) + ": the chunks do not tile the file";
            return f;
        }
        f.bytes += piece.data;
    }
    if (f.bytes.size() != layout_.bytes) {
        f.error = layout_.id + ": the chunks hold " + std::to_string(f.bytes.size()) +
                  " bytes, the header says " + std::to_string(layout_.bytes);
        return f;
    }
    if (const auto hash = sha256_hex(f.bytes); hash != layout_.sha256)
        f.error = layout_.id + ": SHA-256 " + hash + " differs from the header's " + layout_.sha256;
    return f;
}

}  // namespace fg
