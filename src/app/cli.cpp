#include "app/cli.hpp"

#include <boost/program_options.hpp>
#include <set>
#include <sstream>

namespace po = boost::program_options;

namespace fg {

namespace {

const std::set<std::string> kLogLevels = {"trace", "debug",    "info", "warn",
                                          "error", "critical", "off"};

po::options_description describe(CliOptions& o) {
    po::options_description d("firegimbal: wildfire-watch tower daemon\n\nOptions");
    d.add_options()                                                                              //
        ("config,c", po::value(&o.config_path), "config file (INI), see docs/configuration.md")  //
        ("set", po::value(&o.overrides)->composing(),
         "override a key: SECTION.KEY=VALUE (repeatable, wins over the file)")                   //
        ("init", po::bool_switch(&o.init), "run the endstop-finding sequence before capturing")  //
        ("demo", po::bool_switch(&o.demo), "write the bundled test image instead of encoding")   //
        ("display", po::bool_switch(&o.display),
         "show each saved frame in a window (X11; see docs/demo-and-display.md)")  //
        ("sim", po::bool_switch(&o.sim),
         "simulated motor controller in process, simulated cameras where no backend is set")  //
        ("check-config", po::bool_switch(&o.check_config),
         "validate the configuration and exit")  //
        ("log-level", po::value(&o.log_level)->default_value("info"),
         "trace|debug|info|warn|error|critical|off")                        //
        ("version", po::bool_switch(&o.show_version), "print the version")  //
        ("help,h", po::bool_switch(&o.show_help), "print this help");
    return d;
}

}  // namespace

CliOptions parse_cli(int argc, const char* const argv[]) {
    CliOptions o;
    const po::options_description d = describe(o);
    try {
        po::variables_map vm;
        po::store(po::command_line_parser(argc, argv).options(d).run(), vm);
        po::notify(vm);
        o.log_level_given = vm.count("log-level") > 0 && !vm["log-level"].defaulted();
    } catch (const po::error& e) {
        throw UsageError(std::string(e.what()) + " (try --help)");
    }
    if (!kLogLevels.contains(o.log_level)) {
        throw UsageError("--log-level '" + o.log_level +
                         "': allowed trace, debug, info, warn, error, critical, off");
    }
    std::ostringstream help;
    help << d;
    o.help_text = help.str();
    return o;
}

}  // namespace fg
