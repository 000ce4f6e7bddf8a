#include "ingest_plan.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/config_keys.hpp"
#include "core/config_values.hpp"
#include "core/fetch_request.hpp"

namespace fg::ingest {
namespace {

using Json = nlohmann::json;

constexpr std::string_view kPrefix = "GGS/FWT/";
constexpr std::string_view kFetchIdPrefix = "ingest:";

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> out;
    for (std::size_t start = 0;;) {
        const auto at = s.find(sep, start);
        out.push_back(s.substr(start, at == std::string_view::npos ? at : at - start));
        if (at == std::string_view::npos) return out;
        start = at + 1;
    }
}

std::string string_field(const Json& j, const char* key) {
    const auto v = j.find(key);
    return v != j.end() && v->is_string() ? v->get<std::string>() : std::string();
}

}  // namespace

Topic parse_topic(std::string_view topic) {
    Topic t;
    if (!topic.starts_with(kPrefix)) return t;
    const auto parts = split(topic.substr(kPrefix.size()), '/');
    if (parts.empty() || !config::is_name(parts[0], config::kMaxTowerName)) return t;
    t.tower = std::string(parts[0]);
    if (parts.size() == 2 && parts[1] == "CamEvent") t.kind = Topic::Kind::CamEvent;
    if (parts.size() == 2 && parts[1] == "CommandAck") t.kind = Topic::Kind::CommandAck;
    if (parts.size() == 2 && parts[1] == "Availability") t.kind = Topic::Kind::Availability;
    if (parts.size() == 3 && parts[1] == "Image" &&
        config::is_name(parts[2], config::kMaxCameraName)) {
        t.kind = Topic::Kind::Image;
        t.camera = std::string(parts[2]);
    }
    return t;
}

std::vector<std::string> subscriptions(const std::string& group) {
    const std::string share = group.empty() ? std::string() : "$share/" + group + "/";
    return {share + "GGS/FWT/+/CamEvent", share + "GGS/FWT/+/Image/+",
            share + "GGS/FWT/+/CommandAck", "GGS/FWT/+/Availability"};
}

std::variant<ImageId, std::string> parse_cam_event(std::string_view payload) {
    const Json j = Json::parse(payload, nullptr, false);
    if (!j.is_object()) return std::string("CamEvent: not a JSON object");
    std::string id = string_field(j, "id");
    if (id.empty()) id = string_field(j, "tower") + "/" + string_field(j, "file");
    if (auto parsed = parse_image_id(id)) return *parsed;
    return "CamEvent: \"id\" (or \"tower\" and \"file\") must name an image "
           "\"<tower>/<camera>/<ms>.jxl\", got \"" +
           id.substr(0, 80) + "\"";
}

std::string chunk_topic_problem(const Topic& topic, const ImageId& id) {
    if (topic.tower == id.tower && topic.camera == id.camera) return {};
    return "Image chunk: id " + id.text() + " does not belong on the topic of tower " +
           topic.tower + " camera " + topic.camera;
}

std::string fetch_command_id(const ImageId& id, std::uint32_t attempt) {
    return std::string(kFetchIdPrefix) + id.text() + "#" + std::to_string(attempt);
}

std::string fetch_command(const ImageId& id, const std::vector<std::uint32_t>& chunks,
                          std::uint32_t attempt) {
    nlohmann::ordered_json j = {{"cmd", "fetch"}, {"file", id.file()}};
    if (!chunks.empty()) j["chunks"] = chunks;
    j["id"] = fetch_command_id(id, attempt);
    return j.dump();
}

std::optional<FetchAck> parse_fetch_ack(std::string_view payload) {
    const Json j = Json::parse(payload, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    const std::string id = string_field(j, "id");
    std::string_view cid = id;
    if (!cid.starts_with(kFetchIdPrefix)) return std::nullopt;
    cid.remove_prefix(kFetchIdPrefix.size());
    const auto hash = cid.rfind('#');
    if (hash == std::string_view::npos) return std::nullopt;
    const auto image = parse_image_id(cid.substr(0, hash));
    const auto ok = j.find("ok");
    if (!image || ok == j.end() || !ok->is_boolean()) return std::nullopt;
    return FetchAck{*image, ok->get<bool>(), string_field(j, "error")};
}

std::vector<std::uint32_t> missing_chunks(std::uint32_t count,
                                          const std::vector<std::uint32_t>& present) {
    std::vector<std::uint32_t> out;
    auto it = present.begin();
    for (std::uint32_t i = 0; i < count; ++i) {
        while (it != present.end() && *it < i)
            ++it;
        if (it == present.end() || *it != i) out.push_back(i);
    }
    return out;
}

ScanAction decide(const StagedFile& f, const FetchPolicy& policy, UnixMs now) {
    if (f.count && missing_chunks(*f.count, f.present).empty()) return Claim{};
    if (!policy.enabled || (!f.count && !f.expected_at)) return Wait{};
    const UnixMs quiet_since = std::max(f.last_activity, f.last_fetch_at.value_or(0));
    if (now - quiet_since < policy.after.count()) return Wait{};
    if (f.fetches >= policy.attempts)
        return GiveUp{std::to_string(f.fetches) + " fetch attempts brought no complete file"};
    Fetch fetch;
    if (f.count) fetch.chunks = missing_chunks(*f.count, f.present);
    // Nothing staged yet, or more missing than one Command may list (the tower refuses
    // more than kMaxFetchChunks): ask for the whole file.
    if (f.present.empty() || fetch.chunks.size() > kMaxFetchChunks) fetch.chunks.clear();
    fetch.attempt = f.fetches + 1;
    return fetch;
}

}  // namespace fg::ingest
