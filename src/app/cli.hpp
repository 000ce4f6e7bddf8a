#pragma once
// The firegimbal command line (DESIGN.md 2.1). A usage error throws
// UsageError, which main turns into exit code 64 (EX_USAGE).

#include <stdexcept>
#include <string>
#include <vector>

namespace fg {

struct CliOptions {
    std::string config_path;             ///< -c/--config; empty: defaults only
    std::vector<std::string> overrides;  ///< --set SECTION.KEY=VALUE, in order
    bool init = false;                   ///< --init: homing sequence first
    bool demo = false;                   ///< --demo: write the bundled image
    bool display = false;                ///< --display: show saved frames in a window
    bool sim = false;                    ///< --sim: simulated tower in process
    bool check_config = false;           ///< --check-config: validate and exit
    std::string log_level = "info";      ///< --log-level
    bool log_level_given = false;  ///< --log-level was on the command line: wins over [log] level
    bool show_version = false;
    bool show_help = false;
    std::string help_text;  ///< filled for --help
};

class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Parses argv; throws UsageError naming the bad flag and what is allowed.
CliOptions parse_cli(int argc, const char* const argv[]);

}  // namespace fg
