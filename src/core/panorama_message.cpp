#include "core/panorama_message.hpp"

#include <nlohmann/json.hpp>

#include "core/config_keys.hpp"    // kMaxCameraName
#include "core/config_values.hpp"  // is_name
#include "core/header_line.hpp"

namespace fg {

namespace {

using OrderedJson = nlohmann::ordered_json;

bool read_panorama_number(const OrderedJson& j, const char* name, std::uint64_t& out,
                          std::string& error) {
    return read_header_number(j, "panorama", name, out, error);
}

bool read_stops(const OrderedJson& j, std::vector<double>& out, std::string& error) {
    const auto it = j.find("stops");
    if (it != j.end() && it->is_array()) {
        for (const auto& s : *it) {
            if (!s.is_number()) break;
            out.push_back(s.get<double>());
        }
        if (out.size() == it->size()) return true;
    }
    error = "panorama header: \"stops\" must be an array of headings in degrees";
    return false;
}

}  // namespace

std::string panorama_payload(PanoramaHeader header, std::string_view jxl) {
    OrderedJson j;
    j["camera"] = header.camera;
    j["timestamp"] = header.timestamp;
    j["width"] = header.width;
    j["height"] = header.height;
    j["bytes"] = jxl.size();
    j["stops"] = header.stops;
    j["lap"] = header.lap;
    return join_header_line(j, jxl);
}

std::optional<ParsedPanorama> parse_panorama_payload(std::string_view payload, std::string& error) {
    auto split = split_header_line(payload, "panorama", error);
    if (!split) return std::nullopt;
    const OrderedJson& j = split->header;
    ParsedPanorama p;
    const auto cam = j.find("camera");
    if (cam == j.end() || !cam->is_string() ||
        !config::is_name(cam->get<std::string>(), config::kMaxCameraName)) {
        error = "panorama header: \"camera\" must be a camera name ([A-Za-z0-9_-]{1,16})";
        return std::nullopt;
    }
    p.header.camera = cam->get<std::string>();
    std::uint64_t ts = 0, w = 0, h = 0;
    if (!read_panorama_number(j, "timestamp", ts, error) ||
        !read_panorama_number(j, "width", w, error) ||
        !read_panorama_number(j, "height", h, error) ||
        !read_panorama_number(j, "bytes", p.header.bytes, error) ||
        !read_panorama_number(j, "lap", p.header.lap, error) ||
        !read_stops(j, p.header.stops, error))
        return std::nullopt;
    p.header.timestamp = static_cast<UnixMs>(ts);
    p.header.width = static_cast<std::uint32_t>(w);
    p.header.height = static_cast<std::uint32_t>(h);
    p.jxl = split->body;
    if (p.jxl.size() != p.header.bytes) {
        error = "panorama: header says " + std::to_string(p.header.bytes) + " bytes, " +
                std::to_string(p.jxl.size()) + " follow";
        return std::nullopt;
    }
    return p;
}

}  // namespace fg
