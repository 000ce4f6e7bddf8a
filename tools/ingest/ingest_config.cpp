#include "ingest_config.hpp"

#include <ini.h>
#include <sysexits.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/config_values.hpp"

namespace fg::ingest {
namespace {

namespace po = boost::program_options;

struct Entry {
    std::string section, key, value;
};

// inih hands over every key; the checks come after, one at a time, so the first problem
// is the one reported.
int collect(void* user, const char* section, const char* key, const char* value) {
    static_cast<std::vector<Entry>*>(user)->push_back({section, key, value});
    return 1;
}

class IniApplier {
  public:
    IniApplier(const std::string& source, Settings& s) : source_(source), s_(s) {}

    void apply(const Entry& e) {
        const std::string where =
            source_ + ": [" + e.section + "] " + e.key + " = '" + e.value + "'";
        if (!seen_.insert(e.section + "." + e.key).second)
            throw IngestError(EX_CONFIG, where + ": the key is given twice");
        const auto number = [&](double lo, double hi, bool lo_open, const char* unit = "seconds") {
            const auto v = config::parse_number(e.value);
            const config::Range r{lo, hi, lo_open, false};
            if (!v || !r.contains(*v))
                throw IngestError(EX_CONFIG,
                                  where + ": must be a number of " + unit + " in " + r.text());
            return *v;
        };
        const auto integer = [&](long long lo, long long hi) {
            const auto v = config::parse_integer(e.value);
            if (!v || *v < lo || *v > hi)
                throw IngestError(EX_CONFIG, where + ": must be an integer in [" +
                                                 std::to_string(lo) + ", " + std::to_string(hi) +
                                                 "]");
            return *v;
        };
        const std::string k = e.section + "." + e.key;
        if (k == "mqtt.username") {
            s_.username = e.value;
        } else if (k == "mqtt.password_file") {
            s_.password_file = e.value;
        } else if (k == "mqtt.ca_file") {
            s_.ca_file = e.value;
        } else if (k == "mqtt.keepalive_s") {
            s_.keepalive = std::chrono::seconds(integer(5, 3600));
        } else if (k == "mqtt.session_expiry_s") {
            s_.session_expiry_s =
                static_cast<std::uint32_t>(integer(0, std::numeric_limits<std::uint32_t>::max()));
        } else if (k == "ingest.fetch") {
            const auto v = config::parse_bool(e.value);
            if (!v)
                throw IngestError(EX_CONFIG,
                                  where + ": must be on or off (true/false, yes/no, 1/0)");
            s_.fetch.enabled = *v;
        } else if (k == "ingest.fetch_after_s") {
            s_.fetch.after = ms_from_seconds(number(0, 86400, true));
        } else if (k == "ingest.fetch_attempts") {
            s_.fetch.attempts = static_cast<std::uint32_t>(integer(1, 1000));
        } else if (k == "ingest.claim_timeout_s") {
            s_.claim_timeout = ms_from_seconds(number(0, 86400, true));
        } else if (k == "ingest.scan_interval_s") {
            s_.scan_interval = ms_from_seconds(number(0, 60, true));
        } else if (k == "ingest.catch_up_interval_s") {
            s_.catch_up.interval = ms_from_seconds(number(0, 86400, false));
        } else if (k == "ingest.catch_up_settle_s") {
            s_.catch_up.settle = ms_from_seconds(number(0, 86400, false));
        } else if (k == "ingest.catch_up_horizon_h") {
            s_.catch_up.horizon = ms_from_seconds(3600.0 * number(0, 24.0 * 3650, false, "hours"));
        } else if (k == "metrics.textfile") {
            s_.metrics_textfile = e.value;
        } else if (k == "metrics.interval_s") {
            s_.metrics_interval = ms_from_seconds(number(0, 3600, true));
        } else {
            throw IngestError(EX_CONFIG, where + ": unknown key; allowed: " + allowed(e.section));
        }
    }

  private:
    static std::string allowed(const std::string& section) {
        static const std::map<std::string, std::string> keys = {
            {"mqtt", "username, password_file, ca_file, keepalive_s, session_expiry_s"},
            {"ingest",
             "fetch, fetch_after_s, fetch_attempts, claim_timeout_s, scan_interval_s, "
             "catch_up_interval_s, catch_up_settle_s, catch_up_horizon_h"},
            {"metrics", "textfile, interval_s"}};
        const auto it = keys.find(section);
        if (it != keys.end()) return it->second;
        return "no section [" + section + "]; the sections are [mqtt], [ingest], [metrics]";
    }

    const std::string& source_;
    Settings& s_;
    std::set<std::string> seen_;
};

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw IngestError(EX_CONFIG, "config file '" + path + "' cannot be read");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string hostname() {
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0) return "localhost";
    return buf;
}

}  // namespace

void apply_ini(std::string_view text, const std::string& source, Settings& s) {
    std::vector<Entry> entries;
    const std::string copy(text);
    const int rc = ini_parse_string(copy.c_str(), &collect, &entries);
    if (rc > 0)
        throw IngestError(EX_CONFIG, source + ":" + std::to_string(rc) +
                                         ": not INI syntax (expected [section] or key = value)");
    if (rc < 0) throw IngestError(EX_CONFIG, source + ": cannot be parsed");
    IniApplier applier(source, s);
    for (const Entry& e : entries)
        applier.apply(e);
}

std::string default_client_id(const std::string& host, const std::string& group) {
    std::string id = "firegimbal-ingest-" + host + (group.empty() ? "" : "-" + group);
    for (char& c : id)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '-';
    return id.substr(0, 64);
}

bool is_client_id(std::string_view id) {
    if (id.empty() || id.size() > 64 || id == "." || id == "..") return false;
    for (const char c : id)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
            return false;
    return true;
}

Cli parse_cli(int argc, const char* const argv[]) {
    Cli cli;
    std::string uri, archive, config, group, client_id;
    po::options_description opts(
        "firegimbal-ingest: archive the images towers send in chunks (docs/ingest.md)\n\n"
        "  firegimbal-ingest -b URI --archive DIR [--group NAME] [-c ingest.ini] [--client-id "
        "ID]\n\n"
        "Exit: 0 after SIGTERM/SIGINT, 64 usage, 75 another process has this client id,\n"
        "78 bad ingest.ini.\n\nOptions");
    opts.add_options()                                             //
        ("help,h", po::bool_switch(&cli.help), "print this help")  //
        ("broker,b", po::value(&uri),
         "broker URI: tcp://host:port, ssl://...; a comma list for failover")            //
        ("archive", po::value(&archive), "the archive folder (shared by every worker)")  //
        ("group", po::value(&group),
         "share the load: MQTT 5 shared subscriptions $share/NAME/...")                   //
        ("config,c", po::value(&config), "ingest.ini: [mqtt], [ingest], [metrics] keys")  //
        ("client-id", po::value(&client_id),
         "MQTT client id, stable across restarts (default firegimbal-ingest-<host>[-<group>])")  //
        ("log-level", po::value(&cli.settings.log_level), "trace, debug, info, warn, error");
    std::ostringstream help;
    help << opts;
    cli.help_text = help.str();
    try {
        po::variables_map vm;
        po::store(po::command_line_parser(argc, argv).options(opts).run(), vm);
        po::notify(vm);
    } catch (const po::error& e) {
        throw IngestError(EX_USAGE, std::string(e.what()) + " (see --help)");
    }
    if (cli.help) return cli;
    Settings& s = cli.settings;
    if (!config.empty()) apply_ini(read_text(config), config, s);
    s.uris = config::split_list(uri);
    if (s.uris.empty()) throw IngestError(EX_USAGE, "-b URI is required (tcp://host:port)");
    for (const auto& u : s.uris)
        if (const auto why = config::uri_problem(u))
            throw IngestError(EX_USAGE, "-b '" + u + "': " + *why);
    if (archive.empty()) throw IngestError(EX_USAGE, "--archive DIR is required");
    s.archive = archive;
    if (!group.empty() && !config::is_name(group, 64))
        throw IngestError(EX_USAGE, "--group '" + group + "': must be 1-64 of [A-Za-z0-9_-]");
    s.group = group;
    s.client_id = client_id.empty() ? default_client_id(hostname(), group) : client_id;
    if (!is_client_id(s.client_id))
        throw IngestError(EX_USAGE,
                          "--client-id '" + s.client_id + "': must be 1-64 of [A-Za-z0-9_.-]");
    static const std::set<std::string> levels = {"trace", "debug", "info", "warn", "error"};
    if (!levels.contains(s.log_level))
        throw IngestError(EX_USAGE, "--log-level '" + s.log_level +
                                        "': must be trace, debug, info, warn or error");
    return cli;
}

}  // namespace fg::ingest
