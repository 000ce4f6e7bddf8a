#pragma once
// The one validation path (issue 9 item 10): `--check-config` and start-up both
// call startup_problems(), so a configuration passes the check exactly when the
// daemon would start with it. It adds to the pure cross-key rules
// (core/config_check) what needs the filesystem: the storage root and the
// outbox folder can be created and written, the password file can be read.
// Nothing is created or changed here.

#include <string>
#include <vector>

#include "core/config_check.hpp"
#include "core/config_parser.hpp"

namespace fg {

/// Every reason `loaded` cannot start in `run`, each "config.ini:12: ..." (the
/// line or --set of the key when it came from there); empty when it can start.
std::vector<std::string> startup_problems(const LoadedConfig& loaded, const RunContext& run);

/// The filesystem half alone, unlocated (section and key named).
std::vector<ConfigProblem> filesystem_problems(const Config& c);

}  // namespace fg
