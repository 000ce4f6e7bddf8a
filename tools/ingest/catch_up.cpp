#include "catch_up.hpp"

#include <charconv>
#include <nlohmann/json.hpp>

namespace fg::ingest {
namespace {

using Json = nlohmann::json;

constexpr std::string_view kFilesIdPrefix = "ingest-files:";

std::optional<UnixMs> number_of(std::string_view s) {
    UnixMs n = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
    if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return n;
}

// "ingest-files:<since>:<until>:<sent>" -> the span.
std::optional<Span> span_of_id(std::string_view id) {
    if (!id.starts_with(kFilesIdPrefix)) return std::nullopt;
    id.remove_prefix(kFilesIdPrefix.size());
    const auto a = id.find(':');
    const auto b = a == std::string_view::npos ? a : id.find(':', a + 1);
    if (b == std::string_view::npos) return std::nullopt;
    const auto since = number_of(id.substr(0, a));
    const auto until = number_of(id.substr(a + 1, b - a - 1));
    if (!since || !until || *until < *since) return std::nullopt;
    return Span{*since, *until};
}

}  // namespace

std::optional<Span> catch_up_span(std::optional<UnixMs> cursor, const CatchUpPolicy& policy,
                                  UnixMs now) {
    const UnixMs until = now - policy.settle.count();
    const UnixMs since = cursor.value_or(now - policy.horizon.count());
    if (since < 0 || until <= since) return std::nullopt;
    return Span{since, until};
}

std::string files_command(const Span& span, UnixMs now) {
    const nlohmann::ordered_json j = {
        {"cmd", "files"},
        {"since", span.since},
        {"until", span.until},
        {"limit", kCatchUpPage},
        {"id", std::string(kFilesIdPrefix) + std::to_string(span.since) + ":" +
                   std::to_string(span.until) + ":" + std::to_string(now)},
        {"ts", now}};
    return j.dump();
}

std::optional<FilesAck> parse_files_ack(std::string_view payload) {
    const Json j = Json::parse(payload, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    const auto id = j.find("id");
    if (id == j.end() || !id->is_string()) return std::nullopt;
    const auto span = span_of_id(id->get<std::string>());
    const auto ok = j.find("ok");
    if (!span || ok == j.end() || !ok->is_boolean()) return std::nullopt;
    FilesAck ack{*span, ok->get<bool>(), {}, {}, {}};
    if (const auto e = j.find("error"); e != j.end() && e->is_string()) ack.error = *e;
    if (const auto files = j.find("files"); files != j.end() && files->is_array())
        for (const auto& f : *files)
            if (f.is_string()) ack.files.push_back(f.get<std::string>());
    if (const auto next = j.find("next"); next != j.end() && next->is_number_integer())
        ack.next = next->get<UnixMs>();
    if (ack.ok && !j.contains("files")) {
        ack.ok = false;
        ack.error = "the answer lists no \"files\"";
    }
    return ack;
}

std::optional<Span> next_page(const FilesAck& ack) {
    if (!ack.next || *ack.next <= ack.span.since || *ack.next >= ack.span.until)
        return std::nullopt;
    return Span{*ack.next, ack.span.until};
}

}  // namespace fg::ingest
