#pragma once
// spdlog set-up: one line per event worth knowing, on stderr (journald
// captures it under systemd).

#include <string>

namespace fg {

/// level: trace|debug|info|warn|error|critical|off (validated by the CLI).
void setup_logging(const std::string& level);

}  // namespace fg
