#include "core/image_chunk.hpp"

#include <charconv>
#include <nlohmann/json.hpp>

#include "core/config_keys.hpp"
#include "core/config_values.hpp"
#include "core/sha256.hpp"

namespace fg {
namespace {

using Json = nlohmann::json;

std::optional<std::uint64_t> unsigned_field(const Json& h, const char* key) {
    const auto v = h.find(key);
    if (v == h.end() || !v->is_number_unsigned()) return std::nullopt;
    return v->get<std::uint64_t>();
}

/// The header's fields, or why not; the data's size checks come after.
std::variant<ChunkHeader, std::string> header_fields(const Json& h) {
    ChunkHeader c;
    const auto id = h.find("id");
    if (id == h.end() || !id->is_string() || !parse_image_id(id->get<std::string>()))
        return std::string(
            "\"id\" must be a CamEvent id \"<tower>/<camera>/<ms>.jxl\" ([A-Za-z0-9_-] names, "
            "tower 1-32 and camera 1-16 characters, ms 1-19 digits)");
    c.id = id->get<std::string>();
    const auto index = unsigned_field(h, "index");
    const auto count = unsigned_field(h, "count");
    if (!count || *count < 1 || *count > kMaxChunkCount)
        return "\"count\" must be an integer in [1, " + std::to_string(kMaxChunkCount) + "]";
    if (!index || *index >= *count)
        return "\"index\" must be an integer in [0, count - 1] (count " + std::to_string(*count) +
               ")";
    c.index = static_cast<std::uint32_t>(*index);
    c.count = static_cast<std::uint32_t>(*count);
    const auto offset = unsigned_field(h, "offset");
    const auto bytes = unsigned_field(h, "bytes");
    if (!offset || !bytes) return std::string("\"offset\" and \"bytes\" must be integers >= 0");
    c.offset = *offset;
    c.bytes = *bytes;
    const auto sha = h.find("sha256");
    if (sha == h.end() || !sha->is_string() || !is_sha256_hex(sha->get<std::string>()))
        return std::string("\"sha256\" must be 64 lowercase hex digits");
    c.sha256 = sha->get<std::string>();
    return c;
}

}  // namespace

std::string ImageId::file() const {
    return camera + "/" + std::to_string(ms) + ".jxl";
}

std::string ImageId::text() const {
    return tower + "/" + file();
}

std::optional<ImageId> parse_stored_file(std::string_view file) {
    const auto slash = file.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    const std::string_view camera = file.substr(0, slash);
    std::string_view name = file.substr(slash + 1);
    if (!config::is_name(camera, config::kMaxCameraName) || !name.ends_with(".jxl"))
        return std::nullopt;
    name.remove_suffix(4);
    if (name.empty() || name.size() > 19) return std::nullopt;
    for (const char c : name)
        if (c < '0' || c > '9') return std::nullopt;
    UnixMs ms = 0;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), ms);
    if (ec != std::errc{} || end != name.data() + name.size()) return std::nullopt;
    return ImageId{"", std::string(camera), ms};
}

std::optional<ImageId> parse_image_id(std::string_view id) {
    const auto slash = id.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    const std::string_view tower = id.substr(0, slash);
    if (!config::is_name(tower, config::kMaxTowerName)) return std::nullopt;
    auto parsed = parse_stored_file(id.substr(slash + 1));
    if (parsed) parsed->tower = std::string(tower);
    return parsed;
}

std::uint32_t chunk_count(std::uint64_t bytes, std::uint64_t chunk_bytes) {
    if (bytes == 0) return 1;
    return static_cast<std::uint32_t>((bytes + chunk_bytes - 1) / chunk_bytes);
}

ChunkSpan chunk_span(std::uint32_t index, std::uint64_t bytes, std::uint64_t chunk_bytes) {
    const std::uint64_t offset = std::min<std::uint64_t>(bytes, std::uint64_t{index} * chunk_bytes);
    return {offset, std::min(chunk_bytes, bytes - offset)};
}

std::string encode_chunk(const ChunkHeader& h, std::string_view data) {
    // Ordered: the id first, as docs/delivery.md shows it, for a person reading a capture.
    const nlohmann::ordered_json header = {{"id", h.id},       {"index", h.index},
                                           {"count", h.count}, {"offset", h.offset},
                                           {"bytes", h.bytes}, {"sha256", h.sha256}};
    std::string out = header.dump();
    out += '\n';
    out.append(data);
    return out;
}

std::variant<ImageChunk, std::string> parse_chunk(std::string_view payload) {
    const auto nl = payload.substr(0, kMaxChunkHeaderBytes + 1).find('\n');
    if (nl == std::string_view::npos)
        return "Image chunk: no header line (a JSON object, then \\n) in the first " +
               std::to_string(kMaxChunkHeaderBytes) + " bytes";
    const Json h = Json::parse(payload.substr(0, nl), nullptr, false);
    if (!h.is_object()) return std::string("Image chunk: the header line is not a JSON object");
    auto fields = header_fields(h);
    if (auto* why = std::get_if<std::string>(&fields)) return "Image chunk: " + *why;
    ImageChunk chunk{std::get<ChunkHeader>(std::move(fields)), payload.substr(nl + 1)};
    const auto& c = chunk.header;
    if (c.offset > c.bytes || chunk.data.size() > c.bytes - c.offset)
        return "Image chunk: " + std::to_string(chunk.data.size()) + " bytes at offset " +
               std::to_string(c.offset) + " do not fit in a file of " + std::to_string(c.bytes) +
               " bytes";
    return chunk;
}

}  // namespace fg
