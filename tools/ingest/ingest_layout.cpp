#include "ingest_layout.hpp"

#include <charconv>
#include <nlohmann/json.hpp>

#include "core/sha256.hpp"

namespace fg::ingest {
namespace {

template <typename T>
std::optional<T> digits(std::string_view s, std::size_t max_len) {
    if (s.empty() || s.size() > max_len) return std::nullopt;
    for (const char c : s)
        if (c < '0' || c > '9') return std::nullopt;
    T v{};
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
}

std::string ms_text(const ImageId& id) {
    return std::to_string(id.ms);
}

}  // namespace

std::string archive_path(const ImageId& id) {
    return id.tower + "/" + id.camera + "/" + ms_text(id) + ".jxl";
}

std::string staging_path(const ImageId& id) {
    return std::string(kStagingDir) + "/" + id.tower + "/" + id.camera + "/" + ms_text(id);
}

std::string cursor_path(const std::string& tower) {
    return std::string(kStagingDir) + "/" + std::string(kCursorsDir) + "/" + tower;
}

std::string failed_path(const ImageId& id) {
    return std::string(kStagingDir) + "/" + std::string(kFailedDir) + "/" + id.tower + "/" +
           id.camera + "/" + ms_text(id);
}

std::string chunk_file_name(std::uint32_t index, std::uint64_t offset) {
    return std::to_string(index) + "_" + std::to_string(offset) + ".chunk";
}

std::optional<ChunkFileName> parse_chunk_file_name(std::string_view name) {
    if (!name.ends_with(".chunk")) return std::nullopt;
    name.remove_suffix(6);
    const auto sep = name.find('_');
    if (sep == std::string_view::npos) return std::nullopt;
    const auto index = digits<std::uint32_t>(name.substr(0, sep), 10);
    const auto offset = digits<std::uint64_t>(name.substr(sep + 1), 20);
    if (!index || !offset) return std::nullopt;
    return ChunkFileName{*index, *offset};
}

std::string fetch_mark_name(std::uint32_t attempt) {
    return "fetch-" + std::to_string(attempt);
}

std::optional<std::uint32_t> parse_fetch_mark_name(std::string_view name) {
    if (!name.starts_with("fetch-")) return std::nullopt;
    const auto n = digits<std::uint32_t>(name.substr(6), 9);
    if (!n || *n == 0) return std::nullopt;
    return n;
}

std::string claim_name(UnixMs ms, UnixMs at) {
    return std::to_string(ms) + ".claim." + std::to_string(at);
}

std::optional<ClaimName> parse_claim_name(std::string_view name) {
    const auto sep = name.find(".claim.");
    if (sep == std::string_view::npos) return std::nullopt;
    const auto ms = digits<UnixMs>(name.substr(0, sep), 19);
    const auto at = digits<UnixMs>(name.substr(sep + 7), 19);
    if (!ms || !at) return std::nullopt;
    return ClaimName{*ms, *at};
}

std::optional<UnixMs> parse_staging_name(std::string_view name) {
    return digits<UnixMs>(name, 19);
}

std::string layout_text(const ChunkHeader& h) {
    const nlohmann::ordered_json j = {{"count", h.count}, {"bytes", h.bytes}, {"sha256", h.sha256}};
    return j.dump() + "\n";
}

std::optional<ChunkHeader> parse_layout(std::string_view text, const std::string& id) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    const auto count = j.find("count");
    const auto bytes = j.find("bytes");
    const auto sha = j.find("sha256");
    if (count == j.end() || !count->is_number_unsigned() || bytes == j.end() ||
        !bytes->is_number_unsigned() || sha == j.end() || !sha->is_string())
        return std::nullopt;
    ChunkHeader h;
    h.id = id;
    h.count = count->get<std::uint32_t>();
    h.bytes = bytes->get<std::uint64_t>();
    h.sha256 = sha->get<std::string>();
    if (h.count < 1 || h.count > kMaxChunkCount || !is_sha256_hex(h.sha256)) return std::nullopt;
    return h;
}

bool same_layout(const ChunkHeader& a, const ChunkHeader& b) {
    return a.count == b.count && a.bytes == b.bytes && a.sha256 == b.sha256;
}

std::string time_mark_text(std::string_view key, UnixMs t) {
    return nlohmann::json{{std::string(key), t}}.dump() + "\n";
}

std::optional<UnixMs> parse_time_mark(std::string_view text, std::string_view key) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    const auto v = j.find(std::string(key));
    if (v == j.end() || !v->is_number_integer()) return std::nullopt;
    return v->get<UnixMs>();
}

}  // namespace fg::ingest
