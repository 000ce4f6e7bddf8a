#pragma once
// firegimbal-ingest's settings: its flags and its optional ingest.ini (docs/ingest.md
// "Configuration"). Precedence: defaults < ingest.ini < flags (-b, --group, --client-id).
//
// Errors: a bad flag throws IngestError(64, EX_USAGE); a bad ini file throws
// IngestError(78, EX_CONFIG) naming the file, the section and key, the value and what
// is allowed; an unknown section or key is an error (a typo must not fall back to a
// default), as in the daemon's config.ini. main() prints the message and exits with
// the code.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "catch_up.hpp"
#include "core/time.hpp"
#include "ingest_plan.hpp"

namespace fg::ingest {

class IngestError : public std::runtime_error {
  public:
    IngestError(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
    int code() const { return code_; }

  private:
    int code_;
};

struct Settings {
    std::vector<std::string> uris;  ///< -b (a comma list for failover)
    std::filesystem::path archive;  ///< --archive
    std::string group;              ///< --group: shared subscriptions when not empty
    std::string client_id;          ///< --client-id; default_client_id() when not given
    std::string log_level = "info";
    // [mqtt]
    std::string username;
    std::filesystem::path password_file;
    std::filesystem::path ca_file;
    std::chrono::seconds keepalive{30};       ///< keepalive_s [5, 3600]
    std::uint32_t session_expiry_s = 86'400;  ///< [0, 4294967295]; 0: no session kept
    // [ingest]
    FetchPolicy fetch;             ///< fetch, fetch_after_s, fetch_attempts
    Millis claim_timeout{60'000};  ///< claim_timeout_s (0, 86400]
    Millis scan_interval{1'000};   ///< scan_interval_s (0, 60]
    CatchUpPolicy catch_up;        ///< catch_up_interval_s, catch_up_settle_s, catch_up_horizon_h
    // [metrics]
    std::filesystem::path metrics_textfile;  ///< textfile; empty: none written
    Millis metrics_interval{5'000};          ///< interval_s (0, 3600]
};

/// Applies ingest.ini's text (named `source` in messages) to `s`. Throws IngestError(78).
void apply_ini(std::string_view text, const std::string& source, Settings& s);

/// "firegimbal-ingest-<hostname>[-<group>]" with '.' made '-': stable across restarts,
/// so the broker keeps the worker's session (docs/ingest.md "Client id").
std::string default_client_id(const std::string& hostname, const std::string& group);

/// Whether `id` may be a client id here: [A-Za-z0-9_.-]{1,64} (it names a lock file).
bool is_client_id(std::string_view id);

struct Cli {
    Settings settings;
    bool help = false;
    std::string help_text;
};
/// Parses argv (reading -c's file); throws IngestError(64 or 78).
Cli parse_cli(int argc, const char* const argv[]);

}  // namespace fg::ingest
