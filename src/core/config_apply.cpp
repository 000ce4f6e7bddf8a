#include "core/config_apply.hpp"

#include <algorithm>

#include "core/config_check.hpp"
#include "core/config_keys.hpp"
#include "core/config_values.hpp"

namespace fg::config {

namespace {

std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& i : items)
        out += (out.empty() ? "" : ", ") + i;
    return out;
}

CameraConfig* find_camera(Config& c, std::string_view name) {
    auto it = std::find_if(c.cameras.begin(), c.cameras.end(),
                           [&](const CameraConfig& cam) { return cam.name == name; });
    return it == c.cameras.end() ? nullptr : &*it;
}

std::string unknown_section(std::string_view section) {
    auto names = section_names();
    std::string msg = "unknown section [" + std::string(section) + "]";
    if (auto near = closest(section, names)) msg += " (did you mean [" + *near + "]?)";
    return msg + "; sections are " + join(names) + ", camera.NAME";
}

std::string unknown_key(std::string_view section, std::string_view key) {
    auto names = key_names(section);
    bool camera = section.starts_with(kCameraPrefix);
    std::string msg = "unknown key in [" + std::string(section) + "]";
    if (auto near = closest(key, names)) return msg + " (did you mean '" + *near + "'?)";
    for (const auto& other : section_names()) {
        if (other != section && find_global_key(other, key))
            return msg + " (it belongs in [" + other + "])";
    }
    if (!camera && find_camera_key(key)) return msg + " (it belongs in [camera.NAME])";
    return msg + "; its keys are " + join(names);
}

}  // namespace

std::optional<std::string> section_problem(const Config& c, std::string_view section) {
    if (!section.starts_with(kCameraPrefix)) {
        auto names = section_names();
        if (std::find(names.begin(), names.end(), section) == names.end())
            return unknown_section(section);
        return std::nullopt;
    }
    auto name = section.substr(kCameraPrefix.size());
    if (!is_name(name, kMaxCameraName))
        return "camera name '" + std::string(name) + "' in [" + std::string(section) +
               "] must match [A-Za-z0-9_-]{1," + std::to_string(kMaxCameraName) + "}";
    bool exists = std::any_of(c.cameras.begin(), c.cameras.end(),
                              [&](const CameraConfig& cam) { return cam.name == name; });
    if (!exists && c.cameras.size() >= kMaxCameras) {
        std::vector<std::string> have;
        for (const auto& cam : c.cameras)
            have.push_back(cam.name);
        return "[" + std::string(section) + "]: at most " + std::to_string(kMaxCameras) +
               " [camera.NAME] sections are allowed (already have " + join(have) + ")";
    }
    return std::nullopt;
}

void ensure_section(Config& c, std::string_view section) {
    if (!section.starts_with(kCameraPrefix)) return;
    auto name = section.substr(kCameraPrefix.size());
    if (find_camera(c, name)) return;
    c.cameras.push_back(default_camera(std::string(name)));
}

std::optional<std::string> apply_value(Config& c, std::string_view section, std::string_view key,
                                       std::string_view value) {
    if (section.starts_with(kCameraPrefix)) {
        const CameraKey* spec = find_camera_key(key);
        if (!spec) return unknown_key(section, key);
        ensure_section(c, section);
        return spec->set(*find_camera(c, section.substr(kCameraPrefix.size())), value);
    }
    const GlobalKey* spec = find_global_key(section, key);
    if (!spec) return unknown_key(section, key);
    return spec->set(c, value);
}

}  // namespace fg::config
