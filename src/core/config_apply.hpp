#pragma once
// Applying one (section, key, value) to a Config, shared by the INI file and
// --set overrides. Every function returns the problem as text ("must be ...",
// "unknown key ...") without a location: the caller prefixes file:line or the
// override, so both paths produce the same wording.

#include <optional>
#include <string>
#include <string_view>

#include "core/config.hpp"

namespace fg::config {

/// Why `section` cannot be used (unknown, bad camera name, a fifth camera), or nullopt.
std::optional<std::string> section_problem(const Config& c, std::string_view section);

/// Creates the camera of a [camera.NAME] section if it does not exist yet, with
/// its name-dependent defaults (RGB8 for a camera named RGB). `section` must be valid.
void ensure_section(Config& c, std::string_view section);

/// Parses `value` into `key` of a valid `section` (creating its camera if needed).
std::optional<std::string> apply_value(Config& c, std::string_view section, std::string_view key,
                                       std::string_view value);

}  // namespace fg::config
