#pragma once
// Reading config.ini from disk; the parsing itself is pure (core/config_parser.hpp).
// Both functions throw fg::ConfigError for a syntax or range problem (main()
// exits 78, EX_CONFIG); the cross-key and filesystem checks are
// app/startup_check's, run on the result.

#include <string>
#include <vector>

#include "core/config_parser.hpp"

namespace fg {

/// Reads `path` and parses it with `overrides` applied on top ("SECTION.KEY=VALUE").
/// A missing or unreadable file is a ConfigError naming the path and the errno text.
LoadedConfig load_config_file(const std::string& path, const std::vector<std::string>& overrides);

/// No --config given: the built-in defaults with `overrides` applied.
LoadedConfig default_config(const std::vector<std::string>& overrides);

}  // namespace fg
