// The section and key names of the table (config_keys.hpp), for --help and completion.
#include <algorithm>

#include "core/config_keys.hpp"

namespace fg::config {

std::vector<std::string> section_names() {
    std::vector<std::string> names;
    for (const auto& k : global_keys())
        if (std::find(names.begin(), names.end(), k.section) == names.end())
            names.push_back(k.section);
    return names;
}

std::vector<std::string> key_names(std::string_view section) {
    std::vector<std::string> names;
    if (section.starts_with(kCameraPrefix)) {
        for (const auto& k : camera_keys())
            names.push_back(k.key);
    } else {
        for (const auto& k : global_keys())
            if (k.section == section) names.push_back(k.key);
    }
    return names;
}

}  // namespace fg::config
