#pragma once
// config.ini (inih format) + --set overrides -> Config. Pure: the caller reads
// the file (app/config_file.hpp). Precedence: defaults < file < overrides.
//
// Error policy: the first problem throws fg::ConfigError with one message that
// names the source and line (or the override), the section and key, the value
// found and what is allowed, e.g.
//   config.ini:12: [capture] settle_frames = '-1': must be an integer in [0, 100]
//   --set capture.settle_frames=abc: must be an integer in [0, 100]
// main() catches it once and exits 78 (EX_CONFIG). Unknown sections and keys,
// duplicate keys or sections, malformed lines and out-of-range values are all
// errors: a typo must not silently fall back to a default.

#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"
#include "core/config_check.hpp"

namespace fg {

/// A parsed configuration before its cross-key check, with where each key came from.
struct LoadedConfig {
    Config config;
    ConfigOrigins origins;  ///< key or section -> "config.ini:12" / "--set ..."
    std::string source;     ///< the file's name, for problems no line caused
};

/// text: the INI file's contents; source: its name for messages ("config.ini");
/// overrides: "SECTION.KEY=VALUE", split at the last '.' before '=' so
/// "camera.RGB.backend=sim" is section camera.RGB, key backend. Throws the first
/// syntax or range problem; cross-key rules are left to config_problems().
LoadedConfig load_config(std::string_view text, std::string_view source,
                         const std::vector<std::string>& overrides);

/// load_config() then the cross-key check of core/config_check (for a --sim run,
/// so a file without cameras passes): throws the first problem, located.
Config parse_config(std::string_view text, std::string_view source,
                    const std::vector<std::string>& overrides);

/// The cross-key check of a Config built in code (throws the first problem), and
/// the defaults that depend on other keys (client_id = "firegimbal-<tower name>").
void validate(Config& c);

/// Every key with its default, unit, allowed values and meaning (for --help).
std::string describe_keys();

}  // namespace fg
