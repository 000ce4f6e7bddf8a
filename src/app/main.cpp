// firegimbal: the tower daemon. Exit codes: 0 after SIGINT/SIGTERM, 64 for a
// bad flag (EX_USAGE), 78 for a bad configuration (EX_CONFIG), 70 for a bug.

#include <spdlog/spdlog.h>

#include <iostream>

#include "app/cli.hpp"
#include "app/config_file.hpp"
#include "app/daemon.hpp"
#include "app/demo_asset.hpp"
#include "app/logging.hpp"
#include "core/config_parser.hpp"
#include "core/sweep_plan_config.hpp"
#include "fg/version.hpp"
#include "io/malloc_tuning.hpp"

namespace {

constexpr int kExUsage = 64;
constexpr int kExSoftware = 70;
constexpr int kExConfig = 78;

fg::Config load(const fg::CliOptions& cli) {
    if (cli.config_path.empty()) return fg::default_config(cli.overrides);
    return fg::load_config_file(cli.config_path, cli.overrides);
}

}  // namespace

int main(int argc, char** argv) {
    fg::CliOptions cli;
    try {
        cli = fg::parse_cli(argc, argv);
    } catch (const fg::UsageError& e) {
        std::cerr << "firegimbal: " << e.what() << "\n";
        return kExUsage;
    }
    if (cli.show_help) {
        std::cout << cli.help_text << "\nConfiguration keys (file or --set SECTION.KEY=VALUE):\n"
                  << fg::describe_keys();
        return 0;
    }
    if (cli.show_version) {
        std::cout << "firegimbal " << fg::kVersion << "\n";
        return 0;
    }
    try {
        fg::DaemonOptions opt{load(cli), cli.sim, cli.init, cli.demo, {}};
        opt.display = cli.display;
        if (cli.demo) {  // a missing bundled image fails start-up (docs/demo-and-display.md)
            const fg::DemoAsset asset = fg::find_demo_asset();
            opt.demo_file = asset.path.string();
            opt.demo_width = asset.width;
            opt.demo_height = asset.height;
        }
        // Rules that span several keys (a sweep stop beyond the cable limit, ...).
        if (auto problem = fg::sweep_config_problem(opt.config)) throw fg::ConfigError(*problem);
        if (cli.check_config) {
            std::cout << "configuration OK\n";
            return 0;
        }
        fg::setup_logging(cli.log_level);
        fg::tune_malloc_for_large_frames();
        fg::Daemon daemon(std::move(opt));
        return daemon.run();
    } catch (const fg::ConfigError& e) {
        std::cerr << "firegimbal: configuration error: " << e.what() << "\n";
        return kExConfig;
    } catch (const std::exception& e) {
        std::cerr << "firegimbal: fatal: " << e.what() << "\n";
        return kExSoftware;
    }
}
