// firegimbal: the tower daemon. Exit codes (sysexits.h): 0 after SIGINT/SIGTERM,
// EX_USAGE (64) for a bad flag, EX_CONFIG (78) for a bad configuration,
// EX_TEMPFAIL (75) when another daemon holds the storage root, the outbox folder
// or the serial port (io/instance_lock.hpp), EX_SOFTWARE (70) for a bug.
// --check-config takes no lock: it reads and writes nothing, and an operator runs
// it against the file of a running daemon before restarting it.

#include <spdlog/spdlog.h>
#include <sysexits.h>

#include <iostream>

#include "app/cli.hpp"
#include "app/config_source.hpp"
#include "app/daemon.hpp"
#include "app/demo_asset.hpp"
#include "app/logging.hpp"
#include "core/config_parser.hpp"
#include "fg/version.hpp"
#include "io/instance_lock.hpp"
#include "io/malloc_tuning.hpp"

namespace {

fg::DaemonOptions daemon_options(const fg::CliOptions& cli, fg::Config config) {
    fg::DaemonOptions opt;
    opt.config = std::move(config);
    opt.sim = cli.sim;
    opt.init = cli.init;
    opt.demo = cli.demo;
    opt.display = cli.display;
    // SIGHUP: the same file, overrides and checks as now (app/config_source).
    opt.reload = [cli] { return fg::read_checked_config(cli, fg::RunContext{.sim = cli.sim}); };
    if (cli.demo) {  // a missing bundled image fails start-up (docs/demo-and-display.md)
        const fg::DemoAsset asset = fg::find_demo_asset();
        opt.demo_file = asset.path.string();
        opt.demo_width = asset.width;
        opt.demo_height = asset.height;
    }
    return opt;
}

// Every problem on its own line, so one run of --check-config lists them all.
int refuse(const std::vector<std::string>& problems) {
    for (const auto& p : problems)
        std::cerr << fg::stderr_error_prefix() << "firegimbal: configuration error: " << p << "\n";
    return EX_CONFIG;
}

}  // namespace

int main(int argc, char** argv) {
    fg::CliOptions cli;
    try {
        cli = fg::parse_cli(argc, argv);
    } catch (const fg::UsageError& e) {
        std::cerr << "firegimbal: " << e.what() << "\n";
        return EX_USAGE;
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
        // The one validation path: --check-config refuses exactly what start-up would.
        fg::CheckedConfig checked = fg::read_checked_config(cli, fg::RunContext{.sim = cli.sim});
        if (!checked.problems.empty()) return refuse(checked.problems);
        fg::DaemonOptions opt = daemon_options(cli, std::move(checked.loaded->config));
        if (cli.check_config) {
            std::cout << "configuration OK\n";
            return 0;
        }
        fg::setup_logging(opt.config.log.level);
        fg::tune_malloc_for_large_frames();
        fg::Daemon daemon(std::move(opt));
        return daemon.run();
    } catch (const fg::InstanceBusy& e) {  // another daemon has the root, outbox or port
        std::cerr << fg::stderr_error_prefix() << "firegimbal: " << e.what() << "\n";
        return EX_TEMPFAIL;
    } catch (const fg::ConfigError& e) {
        std::cerr << fg::stderr_error_prefix() << "firegimbal: configuration error: " << e.what()
                  << "\n";
        return EX_CONFIG;
    } catch (const std::exception& e) {
        std::cerr << fg::stderr_error_prefix() << "firegimbal: fatal: " << e.what() << "\n";
        return EX_SOFTWARE;
    }
}
