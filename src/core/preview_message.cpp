#include "core/preview_message.hpp"

#include <nlohmann/json.hpp>

#include "core/header_line.hpp"
#include "core/image_chunk.hpp"  // parse_image_id: the same id rule as Image chunks

namespace fg {

namespace {

using OrderedJson = nlohmann::ordered_json;

// Fields that must be unsigned integers, with where each goes.
bool read_number(const OrderedJson& j, const char* name, std::uint64_t& out, std::string& error) {
    return read_header_number(j, "preview", name, out, error);
}

bool read_text(const OrderedJson& j, const char* name, std::string& out, std::string& error) {
    const auto it = j.find(name);
    if (it == j.end() || !it->is_string()) {
        error = std::string("preview header: \"") + name + "\" must be a string";
        return false;
    }
    out = it->get<std::string>();
    return true;
}

}  // namespace

std::string preview_payload(PreviewHeader header, std::string_view jxl) {
    OrderedJson j;
    j["id"] = header.id;
    j["camera"] = header.camera;
    j["timestamp"] = header.timestamp;
    j["width"] = header.width;
    j["height"] = header.height;
    j["bytes"] = jxl.size();
    return join_header_line(j, jxl);
}

std::optional<ParsedPreview> parse_preview_payload(std::string_view payload, std::string& error) {
    auto split = split_header_line(payload, "preview", error);
    if (!split) return std::nullopt;
    const OrderedJson& j = split->header;
    ParsedPreview p;
    std::uint64_t ts = 0, w = 0, h = 0;
    if (!read_text(j, "id", p.header.id, error) ||
        !read_text(j, "camera", p.header.camera, error) ||
        !read_number(j, "timestamp", ts, error) || !read_number(j, "width", w, error) ||
        !read_number(j, "height", h, error) || !read_number(j, "bytes", p.header.bytes, error))
        return std::nullopt;
    if (!parse_image_id(p.header.id)) {  // a station files the preview by it: no paths
        error = "preview header: \"id\" must be <tower>/<camera>/<ms>.jxl (got \"" +
                p.header.id.substr(0, 80) + "\")";
        return std::nullopt;
    }
    p.header.timestamp = static_cast<UnixMs>(ts);
    p.header.width = static_cast<std::uint32_t>(w);
    p.header.height = static_cast<std::uint32_t>(h);
    p.jxl = split->body;
    if (p.jxl.size() != p.header.bytes) {
        error = "preview: header says " + std::to_string(p.header.bytes) + " bytes, " +
                std::to_string(p.jxl.size()) + " follow";
        return std::nullopt;
    }
    return p;
}

}  // namespace fg
