#pragma once
// `status`: the tower's retained Status (and Availability), once or --watch.

#include <string>

#include "ctl_client.hpp"
#include "ctl_options.hpp"

namespace fg::ctl {

int run_status(const Options& options, Client& client);

/// A Status payload as a few lines for people; `availability` is the retained
/// Availability ("online"/"offline", empty if unknown). Unparseable JSON is
/// shown as it is, flagged.
std::string format_status(const std::string& status_json, const std::string& availability);

}  // namespace fg::ctl
