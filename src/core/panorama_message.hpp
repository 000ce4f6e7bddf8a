#pragma once
// The payload of GGS/FWT/<tower>/Panorama/<camera> (docs/delivery.md "Panorama",
// docs/mqtt-api.md): framed like a preview, one line of JSON, a '\n', then the JPEG XL
// codestream of the strip:
//
//   {"camera":"RGB","timestamp":1765572000123,"width":2568,"height":256,"bytes":48211,
//    "stops":[0,30,60,...,330],"lap":3}\n<48211 bytes of JPEG XL>
//
// Pure.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/time.hpp"

namespace fg {

/// <root>/panorama/<camera>/<ms>.jxl: the folder beside the camera folders. config_check
/// refuses a camera of this name (any case), so the two can never share a folder.
inline constexpr const char* kPanoramaFolder = "panorama";

struct PanoramaHeader {
    std::string camera;
    UnixMs timestamp = 0;  ///< the newest tile's image (its file name, Unix ms)
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint64_t bytes = 0;    ///< the codestream's length, after the header line
    std::vector<double> stops;  ///< the plan's headings, degrees, in plan order
    std::uint64_t lap = 0;      ///< this camera's panoramas since the daemon started, from 1
};

/// Header line + codestream; the header's `bytes` is set from `jxl`.
std::string panorama_payload(PanoramaHeader header, std::string_view jxl);

struct ParsedPanorama {
    PanoramaHeader header;
    std::string_view jxl;  ///< into the parsed payload
};

/// Splits a payload as panorama_payload() writes it; nullopt with `error` set when it is
/// not one (no header line, not a JSON object, a field missing or of the wrong type, a
/// camera that is not a config name, or `bytes` not the length that follows).
std::optional<ParsedPanorama> parse_panorama_payload(std::string_view payload, std::string& error);

}  // namespace fg
