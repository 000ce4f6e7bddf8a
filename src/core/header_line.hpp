#pragma once
// The framing the tower's binary messages share (Preview/<camera>, Panorama/<camera>):
// one line of JSON, '\n', then the body (a JPEG XL codestream). JSON never holds a raw
// newline, so the first '\n' ends the header. Pure: no I/O.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace fg {

/// "<header as one line of JSON>\n<body>".
std::string join_header_line(const nlohmann::ordered_json& header, std::string_view body);

struct HeaderLine {
    nlohmann::ordered_json header;  ///< an object
    std::string_view body;          ///< into the payload
};

/// Splits a payload; nullopt and `error` (prefixed with `what`: "preview", "panorama")
/// when there is no header line or it is not a JSON object.
std::optional<HeaderLine> split_header_line(std::string_view payload, const std::string& what,
                                            std::string& error);

/// An unsigned integer field of a header: false, and `error` naming it, when missing or not.
bool read_header_number(const nlohmann::ordered_json& j, const std::string& what, const char* name,
                        std::uint64_t& out, std::string& error);

}  // namespace fg
