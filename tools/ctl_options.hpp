#pragma once
// firegimbalctl's command line: flags, and defaults from the daemon's own
// config file (`-c firegimbal.ini`, parsed by core/config_parser.hpp), so an
// operator on the tower needs no flags at all. Precedence: built-in defaults <
// the config file < flags.

#include <sysexits.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fg::ctl {

/// Exit codes (sysexits.h where one fits); docs/firegimbalctl.md.
inline constexpr int kExOk = 0;
inline constexpr int kExRefused = 1;  ///< the tower answered ok:false
inline constexpr int kExUsage = EX_USAGE;
inline constexpr int kExUnavailable = EX_UNAVAILABLE;  ///< broker unreachable or connection lost
inline constexpr int kExTimeout = EX_TEMPFAIL;         ///< no answer in time
inline constexpr int kExConfig = EX_CONFIG;
inline constexpr int kExInterrupted = 130;

/// A failure that ends the program: the message for stderr and the exit code.
struct CtlError : std::runtime_error {
    CtlError(int exit_code, const std::string& what) : std::runtime_error(what), code(exit_code) {}
    int code;
};

struct Connection {
    std::vector<std::string> uris = {"tcp://127.0.0.1:1883"};  ///< tried in turn
    std::string username;
    std::string password;  ///< read from the password file
    std::string ca_file;
    std::string cert_file;
    std::string key_file;
    bool verify_hostname = true;
    int mqtt_version = 4;  ///< 4 = 3.1.1, 5
};

struct Options {
    Connection connection;
    std::string tower = "T01";
    std::string command;            ///< an MQTT row of the command table, status, events
    std::vector<std::string> args;  ///< point's heading, fetch's FILE, files' SINCE UNTIL
    double timeout_s = 10.0;        ///< for an ack or the first Status
    bool json = false;              ///< status/events: the raw JSON, one line each
    bool watch = false;             ///< status: keep printing every update
    std::optional<long> count;      ///< status --watch / events: stop after this many
    std::string output;             ///< fetch: where the file goes; empty: its name, here
    std::string camera;             ///< panorama --camera: empty = any camera's
    /// [mqtt] command_max_age_s of the config file: the MQTT 5 message expiry of a
    /// Command (the tower refuses it as expired after this anyway); 0 = none.
    double command_max_age_s = 120.0;
};

/// Parses argv. Returns nullopt after printing --help. Throws CtlError with
/// kExUsage (bad flag) or kExConfig (bad config or password file).
std::optional<Options> parse_options(int argc, char** argv);

}  // namespace fg::ctl
