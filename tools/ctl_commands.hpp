#pragma once
// point / sweep / pause / capture / init: publish one Command with a fresh id
// and wait for the CommandAck carrying that id.

#include <string>

#include "ctl_client.hpp"
#include "ctl_options.hpp"

namespace fg::ctl {

/// Returns kExOk when the tower acknowledged ok; throws CtlError otherwise
/// (kExRefused with the tower's reason, kExTimeout when no ack came in time).
int run_command(const Options& options, Client& client);

/// `point`'s argument: a finite decimal number (the tower checks the range, so
/// its own message says what is allowed). Throws CtlError(kExUsage).
double parse_heading_arg(const std::string& text);

/// A Command id unique across operators and runs: host, pid, time, a random part.
std::string fresh_command_id();

}  // namespace fg::ctl
