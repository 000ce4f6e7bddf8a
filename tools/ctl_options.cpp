#include "ctl_options.hpp"

#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/config.hpp"
#include "core/config_keys.hpp"
#include "core/config_parser.hpp"
#include "core/config_values.hpp"
#include "core/operator_command.hpp"

namespace fg::ctl {
namespace {

namespace po = boost::program_options;

// The usage text: the MQTT rows of the one command table, then ctl's own.
std::string usage() {
    std::string u =
        "firegimbalctl: operate a firegimbal tower over MQTT (docs/firegimbalctl.md)\n\n";
    for (const CommandSpec& spec : command_table()) {
        if (!spec.over_mqtt) continue;
        // ctl fetches whole files; single chunks are for a station's ingest.
        const std::string word = spec.arg == CommandArg::File
                                     ? std::string(spec.name) + " FILE [-o PATH]"
                                     : spec.usage();
        u += "  firegimbalctl [options] " + word +
             std::string(word.size() < 12 ? 12 - word.size() : 1, ' ') + std::string(spec.help) +
             "\n";
    }
    return u +
           "  firegimbalctl [options] status [--watch] [--json]\n"
           "  firegimbalctl [options] events [--json]\n"
           "  firegimbalctl [options] panorama [--camera NAME] -o FILE.png\n\n"
           "Commands wait for the tower's CommandAck. Exit: 0 ok, 1 refused by the tower,\n"
           "64 usage, 69 broker unreachable, 75 no answer in time, 78 bad config file.\n\n"
           "Options";
}

// ctl's own commands beside the MQTT rows of the command table.
bool own_command(const std::string& word) {
    return word == "status" || word == "events" || word == "panorama";
}

std::string read_password(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw CtlError(kExConfig, "password file '" + path + "' cannot be read");
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

// The daemon's config file supplies the tower and the whole [mqtt] connection.
void apply_config_file(const std::string& path, Options& o, std::string& password_file) {
    std::ifstream in(path);
    if (!in) throw CtlError(kExConfig, "config file '" + path + "' cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    Config c;
    try {
        c = parse_config(text.str(), path, {});
    } catch (const ConfigError& e) {
        throw CtlError(kExConfig, e.what());
    }
    o.tower = c.tower.name;
    o.connection.uris = c.mqtt.uris;
    o.connection.username = c.mqtt.username;
    o.connection.ca_file = c.mqtt.ca_file;
    o.connection.cert_file = c.mqtt.cert_file;
    o.connection.key_file = c.mqtt.key_file;
    o.connection.verify_hostname = c.mqtt.verify_hostname;
    o.connection.mqtt_version = c.mqtt.version;
    o.command_max_age_s = c.mqtt.command_max_age_s;
    password_file = c.mqtt.password_file;
}

struct Flags {
    po::options_description visible{usage()};
    po::options_description all;
    po::positional_options_description positional;
};

void describe(Flags& f, Options& o) {
    f.visible.add_options()("config,c", po::value<std::string>(),
                            "the daemon's config.ini: tower and [mqtt] settings")(
        "broker,b", po::value<std::vector<std::string>>(),
        "broker URI, tcp://host:port or ssl://host:port (repeat for failover)")(
        "tower,t", po::value<std::string>(), "tower name (topic segment), default T01")(
        "username,u", po::value<std::string>(), "MQTT user name")(
        "password-file", po::value<std::string>(), "file whose first line is the password")(
        "ca-file", po::value<std::string>(), "PEM CA certificates for ssl:// brokers")(
        "cert-file", po::value<std::string>(), "PEM client certificate (TLS)")(
        "key-file", po::value<std::string>(), "PEM client key (TLS)")(
        "no-verify-hostname", "do not check the broker's certificate names its host")(
        "mqtt-version", po::value<std::string>(), "3.1.1 (default) or 5")(
        "timeout", po::value(&o.timeout_s), "seconds to wait for an answer, default 10")(
        "json", po::bool_switch(&o.json), "status/events: print the JSON, one line each")(
        "watch,w", po::bool_switch(&o.watch), "status: print every update")(
        "count,n", po::value<long>(), "status --watch / events: exit after N messages")(
        "camera", po::value(&o.camera), "panorama: this camera's (default: any camera's)")(
        "output,o", po::value(&o.output),
        "fetch: the file to write, default FILE's name here; panorama: the PNG file")(
        "help,h", "print this help");
    po::options_description hidden;
    hidden.add_options()("command", po::value(&o.command))("args", po::value(&o.args));
    f.all.add(f.visible).add(hidden);
    f.positional.add("command", 1).add("args", -1);
}

void apply_flags(const po::variables_map& vm, Options& o, std::string& password_file) {
    auto& c = o.connection;
    if (vm.count("broker")) c.uris = vm["broker"].as<std::vector<std::string>>();
    if (vm.count("tower")) o.tower = vm["tower"].as<std::string>();
    if (vm.count("username")) c.username = vm["username"].as<std::string>();
    if (vm.count("password-file")) password_file = vm["password-file"].as<std::string>();
    if (vm.count("ca-file")) c.ca_file = vm["ca-file"].as<std::string>();
    if (vm.count("cert-file")) c.cert_file = vm["cert-file"].as<std::string>();
    if (vm.count("key-file")) c.key_file = vm["key-file"].as<std::string>();
    if (vm.count("no-verify-hostname")) c.verify_hostname = false;
    if (vm.count("mqtt-version")) {
        const std::string v = vm["mqtt-version"].as<std::string>();
        if (v != "3.1.1" && v != "5") {
            throw CtlError(kExUsage, "--mqtt-version '" + v + "': allowed 3.1.1 or 5");
        }
        c.mqtt_version = v == "5" ? 5 : 4;
    }
    if (vm.count("count")) o.count = vm["count"].as<long>();
}

void check(const Options& o) {
    if (o.command.empty()) throw CtlError(kExUsage, "no command given (try --help)");
    const CommandSpec* spec = find_command(o.command);
    if (!own_command(o.command) && !(spec && spec->over_mqtt)) {
        throw CtlError(kExUsage, "unknown command '" + o.command + "': allowed " +
                                     command_list(true, true) + ", status, events, panorama");
    }
    const bool heading = spec && spec->takes_heading();
    if (spec && spec->arg == CommandArg::File) {
        if (o.args.size() != 1u) {
            throw CtlError(kExUsage,
                           "fetch takes one FILE, e.g. fetch RGB/1765572000123.jxl (asking for "
                           "single chunks is for a station's ingest)");
        }
    } else if (spec && spec->arg == CommandArg::Span) {
        if (o.args.size() > 2u) {
            throw CtlError(kExUsage,
                           "files takes at most SINCE and UNTIL (Unix ms), e.g. files "
                           "1765572000000 1765575600000");
        }
    } else if (o.args.size() != (heading ? 1u : 0u)) {
        throw CtlError(kExUsage, heading ? o.command + " takes one heading in degrees, e.g. " +
                                               o.command + " 123.4"
                                         : o.command + " takes no argument");
    }
    if (!(o.timeout_s > 0.0 && o.timeout_s <= 86400.0)) {
        throw CtlError(kExUsage, "--timeout: allowed seconds in (0, 86400]");
    }
    if (o.command == "panorama" && o.output.empty())
        throw CtlError(kExUsage, "panorama needs -o FILE.png: where to write the panorama");
    const std::string ext = o.output.size() >= 4 ? o.output.substr(o.output.size() - 4) : "";
    if (o.command == "panorama" && !config::iequals(ext, ".png"))  // OpenCV picks by the name
        throw CtlError(kExUsage, "-o '" + o.output + "': the file name must end in .png");
    if (o.command != "panorama" && !o.camera.empty())
        throw CtlError(kExUsage, "--camera is for panorama only");
    if (!o.camera.empty() && !config::is_name(o.camera, config::kMaxCameraName))
        throw CtlError(kExUsage, "--camera '" + o.camera + "': allowed [A-Za-z0-9_-]{1,16}");
    if (o.count && *o.count < 1) throw CtlError(kExUsage, "--count: allowed an integer >= 1");
    if (o.tower.empty()) throw CtlError(kExUsage, "--tower: must not be empty");
}

}  // namespace

std::optional<Options> parse_options(int argc, char** argv) {
    Options o;
    Flags f;
    describe(f, o);
    po::variables_map vm;
    try {
        po::store(po::command_line_parser(argc, argv).options(f.all).positional(f.positional).run(),
                  vm);
        po::notify(vm);
    } catch (const po::error& e) {
        throw CtlError(kExUsage, std::string(e.what()) + " (try --help)");
    }
    if (vm.count("help")) {
        std::cout << f.visible << "\n";
        return std::nullopt;
    }
    std::string password_file;
    if (vm.count("config")) apply_config_file(vm["config"].as<std::string>(), o, password_file);
    apply_flags(vm, o, password_file);
    check(o);
    if (!password_file.empty()) o.connection.password = read_password(password_file);
    return o;
}

}  // namespace fg::ctl
