#pragma once
// Reading config.ini from disk; the parsing itself is pure (core/config_parser.hpp).
// Both functions throw fg::ConfigError (main() exits 78, EX_CONFIG).

#include <string>
#include <vector>

#include "core/config.hpp"

namespace fg {

/// Reads `path` and parses it with `overrides` applied on top ("SECTION.KEY=VALUE").
/// A missing or unreadable file is a ConfigError naming the path and the errno text.
Config load_config_file(const std::string& path, const std::vector<std::string>& overrides);

/// No --config given: the built-in defaults with `overrides` applied, validated.
Config default_config(const std::vector<std::string>& overrides);

}  // namespace fg
