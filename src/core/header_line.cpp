#include "core/header_line.hpp"

namespace fg {

std::string join_header_line(const nlohmann::ordered_json& header, std::string_view body) {
    std::string out = header.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    out += '\n';
    out.append(body);
    return out;
}

std::optional<HeaderLine> split_header_line(std::string_view payload, const std::string& what,
                                            std::string& error) {
    const auto newline = payload.find('\n');
    if (newline == std::string_view::npos) {
        error = what + ": no header line (expected one line of JSON, '\\n', then JPEG XL)";
        return std::nullopt;
    }
    auto j = nlohmann::ordered_json::parse(payload.substr(0, newline), nullptr, false);
    if (!j.is_object()) {
        error = what + " header: not a JSON object";
        return std::nullopt;
    }
    return HeaderLine{std::move(j), payload.substr(newline + 1)};
}

bool read_header_number(const nlohmann::ordered_json& j, const std::string& what, const char* name,
                        std::uint64_t& out, std::string& error) {
    const auto it = j.find(name);
    if (it == j.end() || !it->is_number_unsigned()) {
        error = what + " header: \"" + name + "\" must be an integer >= 0";
        return false;
    }
    out = it->get<std::uint64_t>();
    return true;
}

}  // namespace fg
