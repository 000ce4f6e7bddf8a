#include "tests/support/tower_config.hpp"

#include <algorithm>
#include <sstream>

namespace fg::test {

TowerConfig TowerConfig::simulated(const std::filesystem::path& storage, const std::string& uri) {
    TowerConfig c;
    c.set("tower", "name", "T01");
    c.set("capture", "interval_s", 0LL).set("capture", "settle_frames", 0LL);
    c.set("capture", "trigger_spacing_ms", 50LL);
    c.set("storage", "root", storage.string());
    // Retention's min_free_mb (default 1 GiB) would delete test images on a nearly full
    // dev disk: tests that test retention set it themselves.
    c.set("storage", "min_free_mb", 0LL);
    c.set("mqtt", "uri", uri).set("mqtt", "status_interval_s", 1LL);
    c.set("mqtt", "reconnect_max_s", 1LL);
    c.set("sim", "slew_deg_s", 180LL).set("sim", "accel_deg_s2", 720LL);
    c.set("sim", "settle_ms", 100LL);
    return c.cameras({"RGB", "NIR"}, 160, 120);
}

TowerConfig::Section& TowerConfig::section(const std::string& name) {
    for (auto& s : sections_)
        if (s.name == name) return s;
    sections_.push_back({name, {}});
    return sections_.back();
}

TowerConfig& TowerConfig::set(const std::string& section_name, const std::string& key,
                              const std::string& value) {
    auto& keys = section(section_name).keys;
    const auto it =
        std::find_if(keys.begin(), keys.end(), [&](const auto& kv) { return kv.first == key; });
    if (it == keys.end()) {
        keys.emplace_back(key, value);
    } else {
        it->second = value;
    }
    return *this;
}

TowerConfig& TowerConfig::set(const std::string& section_name, const std::string& key,
                              double value) {
    std::ostringstream v;
    v << value;
    return set(section_name, key, v.str());
}

TowerConfig& TowerConfig::remove(const std::string& section_name, const std::string& key) {
    auto& keys = section(section_name).keys;
    std::erase_if(keys, [&](const auto& kv) { return kv.first == key; });
    return *this;
}

TowerConfig& TowerConfig::remove_section(const std::string& section_name) {
    std::erase_if(sections_, [&](const Section& s) { return s.name == section_name; });
    return *this;
}

TowerConfig& TowerConfig::cameras(const std::vector<std::string>& names, int width, int height) {
    std::erase_if(sections_, [](const Section& s) { return s.name.starts_with("camera."); });
    for (const auto& name : names)
        set("camera." + name, "width", static_cast<long long>(width))
            .set("camera." + name, "height", static_cast<long long>(height));
    return *this;
}

std::string TowerConfig::ini() const {
    std::ostringstream out;
    for (const auto& s : sections_) {
        out << "[" << s.name << "]\n";
        for (const auto& [key, value] : s.keys)
            out << key << " = " << value << "\n";
    }
    return out.str();
}

}  // namespace fg::test
