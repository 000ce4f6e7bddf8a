#pragma once
// The configuration the command line names: -c/--config, --set, and
// --log-level (which wins over [log] level, like a --set). Start-up and SIGHUP
// both read it here and run the one validation path (app/startup_check), so a
// reloaded file is refused with exactly the messages start-up would print.

#include <optional>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "core/config_check.hpp"
#include "core/config_parser.hpp"

namespace fg {

struct CheckedConfig {
    std::optional<LoadedConfig> loaded;  ///< set when the file parsed
    std::vector<std::string> problems;   ///< every reason it cannot run; empty: it can
};

/// Reads and checks the configuration for a run in `run`; never throws for a bad file.
CheckedConfig read_checked_config(const CliOptions& cli, const RunContext& run);

}  // namespace fg
