#pragma once
// The declarative table of every config key: section, key, unit, what is
// allowed, default and meaning, plus the setter that parses a value into the
// Config. It drives the INI parser, --set overrides, --help and the docs, so a
// key is added in exactly one place (config_keys.cpp) besides config.hpp.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"

namespace fg::config {

template <class Target>
struct KeySpec {
    std::string section;  ///< "capture"; "camera.NAME" for camera keys
    std::string key;      ///< "settle_frames"
    std::string unit;     ///< "s", "ms", "px"; empty when none
    std::string allowed;  ///< what is valid, completing "must be ...": "an integer in [0, 100]"
    std::string default_text;  ///< the default as an operator would write it
    std::string doc;           ///< one-line meaning
    /// Parses `value` into the target: the problem ("must be ...") or nullopt when stored.
    std::function<std::optional<std::string>(Target&, std::string_view value)> set;
};

using GlobalKey = KeySpec<Config>;
using CameraKey = KeySpec<CameraConfig>;

/// The section prefix of camera sections: [camera.NAME].
inline constexpr std::string_view kCameraPrefix = "camera.";
inline constexpr std::size_t kMaxCameras = 4;
inline constexpr std::size_t kMaxCameraName = 16;
inline constexpr std::size_t kMaxTowerName = 32;

/// Every key outside [camera.*], in documentation order.
const std::vector<GlobalKey>& global_keys();
/// The keys of a [camera.NAME] section.
const std::vector<CameraKey>& camera_keys();

const GlobalKey* find_global_key(std::string_view section, std::string_view key);
const CameraKey* find_camera_key(std::string_view key);

/// The fixed section names in table order (tower, serial, ...), without camera.NAME.
std::vector<std::string> section_names();
/// The key names of one fixed section, or of a camera section when section is "camera.NAME".
std::vector<std::string> key_names(std::string_view section);

}  // namespace fg::config
