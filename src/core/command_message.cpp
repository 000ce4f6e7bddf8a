#include "core/command_message.hpp"

#include <algorithm>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "core/control_message.hpp"
#include "core/fetch_request.hpp"
#include "core/file_listing.hpp"

namespace fg {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// "point, sweep, pause, capture, init": the MQTT rows of the one command table.
const std::string& allowed_cmds() {
    static const std::string list = command_list(true, false);
    return list;
}

constexpr const char* kExample = R"({"cmd":"point","heading":123.4,"id":"a1"})";
constexpr std::size_t kMaxQuoted = 200;  // longest bit of the payload an error repeats

// Offset of the first byte that does not belong to a well-formed UTF-8
// sequence (overlong forms, surrogates, > U+10FFFF), or npos.
std::size_t invalid_utf8_at(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto b0 = static_cast<unsigned char>(s[i]);
        std::size_t len = 1;
        unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
        if (b0 < 0x80) {
            ++i;
            continue;
        }
        if (b0 >= 0xC2 && b0 <= 0xDF) {
            len = 2;
        } else if (b0 >= 0xE0 && b0 <= 0xEF) {
            len = 3;
            lo = b0 == 0xE0 ? 0xA0 : 0x80;
            hi = b0 == 0xED ? 0x9F : 0xBF;
        } else if (b0 >= 0xF0 && b0 <= 0xF4) {
            len = 4;
            lo = b0 == 0xF0 ? 0x90 : 0x80;
            hi = b0 == 0xF4 ? 0x8F : 0xBF;
        } else {
            return i;
        }
        if (i + len > s.size()) return i;
        for (std::size_t k = 1; k < len; ++k) {
            const auto b = static_cast<unsigned char>(s[i + k]);
            if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return i;
        }
        i += len;
    }
    return std::string_view::npos;
}

bool blank(std::string_view s) {
    return s.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

std::string clipped(std::string s) {
    if (s.size() > kMaxQuoted) s = s.substr(0, kMaxQuoted) + "...";
    return s;
}

// A key or value from the payload, repeated in an error (which is logged and
// acked): escaped, so a newline or a terminal escape in it cannot forge a log line.
std::string quoted_input(std::string_view s) {
    return escape_payload(s, kMaxQuoted);
}

CommandRejection reject(std::string why, CommandId id = {}) {
    return CommandRejection{std::move(id), "Command: " + std::move(why)};
}

// nlohmann's "[json.exception.parse_error.101] parse error at ..." without the tag.
std::string parse_error_text(const Json::exception& e) {
    std::string s = e.what();
    if (s.starts_with("[json.exception.")) {
        const auto close = s.find("] ");
        if (close != std::string::npos) s = s.substr(close + 2);
    }
    return clipped(s);
}

// Parses with duplicate top-level fields detected (nlohmann keeps the last silently).
std::variant<Json, CommandRejection> parse_json(std::string_view payload) {
    std::set<std::string> seen;
    std::string duplicate;
    const Json::parser_callback_t cb = [&](int depth, Json::parse_event_t event, Json& parsed) {
        if (event == Json::parse_event_t::key && depth == 1 && parsed.is_string()) {
            if (!seen.insert(parsed.get<std::string>()).second && duplicate.empty()) {
                duplicate = parsed.get<std::string>();
            }
        }
        return true;
    };
    try {
        Json j = Json::parse(payload.begin(), payload.end(), cb);
        if (!duplicate.empty()) {
            return reject("field \"" + quoted_input(duplicate) + "\" appears more than once");
        }
        return j;
    } catch (const Json::exception& e) {
        return reject("payload is not valid JSON (" + parse_error_text(e) +
                      "); allowed: a JSON object such as " + kExample +
                      " (NaN and Infinity are not JSON numbers)");
    }
}

// The id, or an error text when there is one but it is not allowed.
std::variant<CommandId, std::string> read_id(const Json& j) {
    const auto it = j.find("id");
    if (it == j.end() || it->is_null()) return CommandId{};  // null: the same as no id
    const std::string allowed = "\"id\" must be a string of 1 to " +
                                std::to_string(kMaxCommandIdBytes) + " bytes or an integer";
    if (it->is_number_integer() && !it->is_number_unsigned()) {
        return CommandId{it->get<std::int64_t>()};
    }
    if (it->is_number_unsigned()) {
        if (it->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
            return allowed + " (this integer is too large)";
        }
        return CommandId{static_cast<std::int64_t>(it->get<std::uint64_t>())};
    }
    if (it->is_string()) {
        const auto& s = it->get_ref<const std::string&>();
        if (s.empty() || s.size() > kMaxCommandIdBytes) {
            return allowed + " (got a string of " + std::to_string(s.size()) + " bytes)";
        }
        return CommandId{s};
    }
    return allowed + " (got " + std::string(it->type_name()) + ")";
}

std::optional<std::string> unknown_field(const Json& j, const std::string& cmd,
                                         const std::set<std::string>& allowed) {
    for (const auto& [key, value] : j.items()) {
        if (allowed.count(key)) continue;
        std::string list;
        for (const auto& a : allowed)
            list += (list.empty() ? "" : ", ") + a;
        return "unknown field \"" + quoted_input(key) + "\" for cmd \"" + quoted_input(cmd) +
               "\"; allowed fields: " + list;
    }
    return std::nullopt;
}

// The optional `ts`: when the station sent the Command, Unix milliseconds.
std::variant<std::optional<UnixMs>, std::string> read_ts(const Json& j) {
    const auto it = j.find("ts");
    if (it == j.end() || it->is_null()) return std::optional<UnixMs>{};
    const bool integer = it->is_number_integer() &&
                         (!it->is_number_unsigned() ||
                          it->get<std::uint64_t>() <= static_cast<std::uint64_t>(INT64_MAX));
    if (!integer || it->get<std::int64_t>() < 0) {
        return "\"ts\" must be the time the Command was sent, an integer of Unix milliseconds "
               ">= 0, e.g. 1766000000000 (got " +
               (it->is_number() ? quoted_input(it->dump()) : std::string(it->type_name())) + ")";
    }
    return std::optional<UnixMs>{it->get<std::int64_t>()};
}

// {"cmd":"fetch","file":"RGB/1765572000123.jxl","chunks":[3,7]}: the file and the
// indices checked by core/fetch_request.
std::variant<OperatorCommand, std::string> read_fetch(const Json& j, const std::string& cmd) {
    static const std::set<std::string> kFetch = {"cmd", "file", "chunks", "id", "ts"};
    if (auto bad = unknown_field(j, cmd, kFetch)) return *bad;
    const auto file = j.find("file");
    if (file == j.end() || !file->is_string()) {
        return std::string("fetch needs \"file\", a string such as \"RGB/1765572000123.jxl\"");
    }
    std::vector<std::int64_t> chunks;
    if (const auto list = j.find("chunks"); list != j.end() && !list->is_null()) {
        const std::string allowed = "an array of chunk indices (integers >= 0), e.g. [3, 7]";
        if (!list->is_array()) return "\"chunks\" must be " + allowed;
        for (const auto& item : *list) {
            if (!item.is_number_integer()) return "\"chunks\" must be " + allowed;
            chunks.push_back(item.is_number_unsigned()
                                 ? static_cast<std::int64_t>(std::min<std::uint64_t>(
                                       item.get<std::uint64_t>(), INT64_MAX))
                                 : item.get<std::int64_t>());
        }
    }
    auto fetch = make_fetch(file->get<std::string>(), chunks);
    if (auto* bad = std::get_if<std::string>(&fetch)) return *bad;
    return OperatorCommand{std::get<op::Fetch>(std::move(fetch))};
}

// An integer field of `files`: absent or null -> nullopt; not an integer -> why not.
std::variant<std::optional<std::int64_t>, std::string> integer_field(const Json& j,
                                                                     const char* name,
                                                                     const std::string& allowed) {
    const auto it = j.find(name);
    if (it == j.end() || it->is_null()) return std::optional<std::int64_t>{};
    if (it->is_number_unsigned()) {
        return std::optional<std::int64_t>{static_cast<std::int64_t>(
            std::min<std::uint64_t>(it->get<std::uint64_t>(), INT64_MAX))};
    }
    if (it->is_number_integer()) return std::optional<std::int64_t>{it->get<std::int64_t>()};
    return "\"" + std::string(name) + "\" must be " + allowed + " (got " +
           std::string(it->type_name()) + ")";
}

// {"cmd":"files","since":1765572000000,"until":1765575600000,"limit":500}: every field
// optional, checked by core/file_listing.
std::variant<OperatorCommand, std::string> read_files(const Json& j, const std::string& cmd) {
    static const std::set<std::string> kFiles = {"cmd", "since", "until", "limit", "id", "ts"};
    if (auto bad = unknown_field(j, cmd, kFiles)) return *bad;
    const std::string time = "an integer of Unix milliseconds >= 0, e.g. 1765572000000";
    const auto since = integer_field(j, "since", time);
    if (auto* bad = std::get_if<std::string>(&since)) return *bad;
    const auto until = integer_field(j, "until", time);
    if (auto* bad = std::get_if<std::string>(&until)) return *bad;
    const auto limit =
        integer_field(j, "limit", "an integer from 1 to " + std::to_string(kMaxListedFiles));
    if (auto* bad = std::get_if<std::string>(&limit)) return *bad;
    auto files = make_files(std::get<0>(since).value_or(0), std::get<0>(until),
                            std::get<0>(limit).value_or(kDefaultListedFiles));
    if (auto* bad = std::get_if<std::string>(&files)) return *bad;
    return OperatorCommand{std::get<op::Files>(files)};
}

// The command named by `cmd` (a row of the one command table), its fields
// checked (not the heading's range).
std::variant<OperatorCommand, std::string> read_command(const Json& j, const std::string& cmd) {
    static const std::set<std::string> kBare = {"cmd", "id", "ts"};
    static const std::set<std::string> kPoint = {"cmd", "heading", "id", "ts"};
    const CommandSpec* spec = find_command(cmd);
    if (!spec || !spec->over_mqtt) {
        return "unknown cmd \"" + quoted_input(cmd) + "\"; allowed: " + allowed_cmds();
    }
    if (spec->arg == CommandArg::File) return read_fetch(j, cmd);
    if (spec->arg == CommandArg::Span) return read_files(j, cmd);
    if (auto bad = unknown_field(j, cmd, spec->takes_heading() ? kPoint : kBare)) return *bad;
    if (!spec->takes_heading()) return spec->make(0.0, {});
    const auto it = j.find("heading");
    const std::string allowed = "a number of degrees in [0, 360), e.g. 123.4";
    if (it == j.end()) return cmd + " needs \"heading\": " + allowed;
    if (!it->is_number()) {
        return "\"heading\" must be " + allowed + " (got " + std::string(it->type_name()) + ")";
    }
    return spec->make(it->get<double>(), {});
}

// Checks that need no JSON: size, emptiness, encoding.
std::optional<CommandRejection> check_bytes(std::string_view payload) {
    if (payload.size() > kMaxCommandPayload) {
        return reject("payload is too long (" + std::to_string(payload.size()) +
                      " bytes); allowed: at most " + std::to_string(kMaxCommandPayload) +
                      " bytes of JSON such as " + kExample);
    }
    if (blank(payload)) {
        return reject(std::string("payload is empty; allowed: a JSON object such as ") + kExample);
    }
    // JSON itself stops at nothing, but nlohmann's reader takes NUL as the end.
    if (const auto at = payload.find('\0'); at != std::string_view::npos) {
        return reject("payload contains a NUL byte (byte " + std::to_string(at) +
                      "); allowed: UTF-8 JSON such as " + kExample);
    }
    if (const auto at = invalid_utf8_at(payload); at != std::string_view::npos) {
        return reject("payload is not valid UTF-8 (byte " + std::to_string(at) +
                      "); allowed: UTF-8 JSON such as " + kExample);
    }
    return std::nullopt;
}

Json id_json(const CommandId& id) {
    return std::visit(
        [](const auto& v) -> Json {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::monostate>) {
                return nullptr;
            } else {
                return v;
            }
        },
        id);
}

}  // namespace

std::variant<CommandMessage, CommandRejection> parse_command(std::string_view payload) {
    if (auto bad = check_bytes(payload)) return std::move(*bad);
    auto parsed = parse_json(payload);
    if (auto* bad = std::get_if<CommandRejection>(&parsed)) return std::move(*bad);
    const Json& j = std::get<Json>(parsed);
    if (!j.is_object()) {
        return reject("payload must be a JSON object such as " + std::string(kExample) + " (got " +
                      std::string(j.type_name()) + ")");
    }
    auto id = read_id(j);
    if (auto* bad = std::get_if<std::string>(&id)) return reject(*bad);
    const CommandId& cid = std::get<CommandId>(id);
    const auto cmd = j.find("cmd");
    if (cmd == j.end()) {
        return reject("missing field \"cmd\"; allowed: " + allowed_cmds(), cid);
    }
    if (!cmd->is_string()) {
        return reject("\"cmd\" must be a string, one of " + allowed_cmds() + " (got " +
                          std::string(cmd->type_name()) + ")",
                      cid);
    }
    auto command = read_command(j, cmd->get<std::string>());
    if (auto* bad = std::get_if<std::string>(&command)) return reject(*bad, cid);
    auto ts = read_ts(j);
    if (auto* bad = std::get_if<std::string>(&ts)) return reject(*bad, cid);
    return CommandMessage{cid, std::get<OperatorCommand>(std::move(command)),
                          std::get<std::optional<UnixMs>>(ts)};
}

std::string ack_json(const CommandId& id, const CommandResult& result) {
    OrderedJson j;
    j["id"] = id_json(id);
    j["ok"] = result.ok;
    if (!result.ok) j["error"] = result.error;
    if (result.ok && result.listing) {
        j["files"] = result.listing->files;
        j["next"] = result.listing->next ? OrderedJson(*result.listing->next) : OrderedJson();
    }
    return j.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
}

std::string command_json(const OperatorCommand& command, const CommandId& id,
                         std::optional<UnixMs> ts) {
    if (!command_spec(command).over_mqtt) {
        throw std::invalid_argument("a raw motor command cannot be sent as a Command");
    }
    OrderedJson j;
    j["cmd"] = command_name(command);
    if (const auto* p = std::get_if<op::Point>(&command)) j["heading"] = p->heading_deg;
    if (const auto* f = std::get_if<op::Fetch>(&command)) {
        j["file"] = f->file;
        if (!f->chunks.empty()) j["chunks"] = f->chunks;
    }
    if (const auto* f = std::get_if<op::Files>(&command)) {
        j["since"] = f->since;
        if (f->until) j["until"] = *f->until;
        j["limit"] = f->limit;
    }
    if (!std::holds_alternative<std::monostate>(id)) j["id"] = id_json(id);
    if (ts) j["ts"] = *ts;
    return j.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
}

std::optional<CommandAck> parse_ack(std::string_view payload) {
    if (payload.size() > kMaxAckPayload) return std::nullopt;
    const Json j = Json::parse(payload.begin(), payload.end(), nullptr, false);
    if (!j.is_object()) return std::nullopt;
    const auto ok = j.find("ok");
    if (ok == j.end() || !ok->is_boolean()) return std::nullopt;
    auto id = read_id(j);
    if (!std::holds_alternative<CommandId>(id)) return std::nullopt;
    CommandAck ack{std::get<CommandId>(id), ok->get<bool>(), {}, {}};
    const auto error = j.find("error");
    if (error != j.end() && error->is_string()) ack.error = error->get<std::string>();
    if (!ack.ok && ack.error.empty()) ack.error = "(the tower gave no reason)";
    if (const auto files = j.find("files"); files != j.end() && files->is_array()) {
        FileListing listing;
        for (const auto& f : *files)
            if (f.is_string()) listing.files.push_back(f.get<std::string>());
        if (const auto next = j.find("next"); next != j.end() && next->is_number_integer())
            listing.next = next->get<std::int64_t>();
        ack.listing = std::move(listing);
    }
    return ack;
}

std::string describe_id(const CommandId& id) {
    return id_json(id).dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace fg
