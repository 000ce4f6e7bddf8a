#pragma once
// The payload of GGS/FWT/<tower>/Preview/<camera> (docs/delivery.md, docs/mqtt-api.md):
// one line of JSON naming the image, a '\n', then the JPEG XL codestream:
//
//   {"id":"T01/RGB/1765572000123.jxl","camera":"RGB","timestamp":1765572000123,
//    "width":534,"height":640,"bytes":31234}\n<31234 bytes of JPEG XL>
//
// The header is what MQTT 3.1.1 cannot carry (no user properties): it ties the preview
// to its CamEvent by `id`, so a station need not rely on message order. Pure.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/time.hpp"

namespace fg {

struct PreviewHeader {
    std::string id;      ///< the CamEvent's id: "<tower>/<camera>/<timestamp>.jxl"
    std::string camera;  ///< as in the topic
    UnixMs timestamp = 0;
    std::uint32_t width = 0;  ///< the preview as displayed (after its stored rotation)
    std::uint32_t height = 0;
    std::uint64_t bytes = 0;  ///< the codestream's length, after the header line
};

/// Header line + codestream; the header's `bytes` is set from `jxl`.
std::string preview_payload(PreviewHeader header, std::string_view jxl);

struct ParsedPreview {
    PreviewHeader header;
    std::string_view jxl;  ///< into the parsed payload
};

/// Splits a payload as preview_payload() writes it; nullopt with `error` set when it is
/// not one (no header line, not a JSON object, a field missing or of the wrong type, an
/// `id` that is not `<tower>/<camera>/<ms>.jxl` (core/image_chunk's rule), or `bytes` not
/// the length that follows). Unknown fields are ignored.
std::optional<ParsedPreview> parse_preview_payload(std::string_view payload, std::string& error);

}  // namespace fg
