#include "app/config_source.hpp"

#include "app/config_file.hpp"
#include "app/startup_check.hpp"

namespace fg {

CheckedConfig read_checked_config(const CliOptions& cli, const RunContext& run) {
    std::vector<std::string> overrides = cli.overrides;
    if (cli.log_level_given) overrides.push_back("log.level=" + cli.log_level);
    CheckedConfig out;
    try {
        out.loaded = cli.config_path.empty() ? default_config(overrides)
                                             : load_config_file(cli.config_path, overrides);
    } catch (const ConfigError& e) {
        out.problems.emplace_back(e.what());
        return out;
    }
    out.problems = startup_problems(*out.loaded, run);
    return out;
}

}  // namespace fg
