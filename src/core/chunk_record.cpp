#include "core/chunk_record.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/sha256.hpp"

namespace fg {

namespace {

std::optional<std::uint64_t> unsigned_field(const nlohmann::json& j, const char* name) {
    const auto it = j.find(name);
    if (it == j.end() || !it->is_number_unsigned()) return std::nullopt;
    return it->get<std::uint64_t>();
}

}  // namespace

std::string encode_chunk_record(const ChunkRecord& r) {
    const nlohmann::ordered_json j = {{"file", r.file},   {"index", r.index},
                                      {"count", r.count}, {"chunk_bytes", r.chunk_bytes},
                                      {"bytes", r.bytes}, {"sha256", r.sha256}};
    return j.dump();
}

std::optional<ChunkRecord> parse_chunk_record(std::string_view text) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    ChunkRecord r;
    const auto file = j.find("file");
    const auto sha = j.find("sha256");
    if (file == j.end() || !file->is_string() || sha == j.end() || !sha->is_string())
        return std::nullopt;
    r.file = file->get<std::string>();
    r.sha256 = sha->get<std::string>();
    const auto index = unsigned_field(j, "index");
    const auto count = unsigned_field(j, "count");
    const auto chunk_bytes = unsigned_field(j, "chunk_bytes");
    const auto bytes = unsigned_field(j, "bytes");
    if (!index || !count || !chunk_bytes || !bytes) return std::nullopt;
    if (*count < 1 || *count > kMaxChunkCount || *index >= *count || *chunk_bytes < 1)
        return std::nullopt;
    if (*count != chunk_count(*bytes, *chunk_bytes)) return std::nullopt;
    if (!parse_stored_file(r.file) || !is_sha256_hex(r.sha256)) return std::nullopt;
    r.index = static_cast<std::uint32_t>(*index);
    r.count = static_cast<std::uint32_t>(*count);
    r.chunk_bytes = *chunk_bytes;
    r.bytes = *bytes;
    return r;
}

std::vector<ChunkRecord> chunk_records(const std::string& file, std::uint64_t bytes,
                                       std::uint64_t chunk_bytes, const std::string& sha256,
                                       const std::vector<std::uint32_t>& indices) {
    const std::uint32_t count = chunk_count(bytes, chunk_bytes);
    std::vector<std::uint32_t> wanted = indices;
    if (wanted.empty()) {
        for (std::uint32_t i = 0; i < count; ++i)
            wanted.push_back(i);
    }
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    std::vector<ChunkRecord> out;
    for (const std::uint32_t i : wanted) {
        if (i >= count) break;
        out.push_back(ChunkRecord{file, i, count, chunk_bytes, bytes, sha256});
    }
    return out;
}

ChunkHeader chunk_header(const ChunkRecord& r, const std::string& tower) {
    const ChunkSpan span = chunk_span(r.index, r.bytes, r.chunk_bytes);
    return ChunkHeader{tower + "/" + r.file, r.index, r.count, span.offset, r.bytes, r.sha256};
}

}  // namespace fg
