#pragma once
// Test support: the daemon's INI file, built from sections instead of a
// hand-written string, so each test states only what it changes.
//
//   auto c = TowerConfig::simulated(storage, broker.uri());   // the common tower
//   c.set("capture", "interval_s", 3600).cameras({"RGB"}, 64, 48);
//   write_file(path, c.ini());
//
// Sections and keys keep the order in which they were first set; set() on an
// existing key replaces its value in place.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace fg::test {

class TowerConfig {
  public:
    /// Tower T01 on the simulator (--sim): back-to-back cycles without settle
    /// frames, triggers 50 ms apart, Status every second, reconnects within a
    /// second, a gimbal slewing 180 deg/s, cameras RGB and NIR at 160x120; no retention
    /// ([storage] min_free_mb = 0, so a nearly full disk deletes nothing).
    static TowerConfig simulated(const std::filesystem::path& storage, const std::string& uri);

    TowerConfig& set(const std::string& section, const std::string& key, const std::string& value);
    TowerConfig& set(const std::string& section, const std::string& key, const char* value) {
        return set(section, key, std::string(value));
    }
    TowerConfig& set(const std::string& section, const std::string& key, long long value) {
        return set(section, key, std::to_string(value));
    }
    TowerConfig& set(const std::string& section, const std::string& key, double value);
    TowerConfig& remove(const std::string& section, const std::string& key);
    TowerConfig& remove_section(const std::string& section);
    /// Replaces every [camera.*] section with `names`, each width x height.
    TowerConfig& cameras(const std::vector<std::string>& names, int width, int height);

    std::string ini() const;

  private:
    struct Section {
        std::string name;
        std::vector<std::pair<std::string, std::string>> keys;
    };
    Section& section(const std::string& name);
    std::vector<Section> sections_;
};

}  // namespace fg::test
