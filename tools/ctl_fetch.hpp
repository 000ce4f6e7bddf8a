#pragma once
// `fetch FILE`: asks the tower for one saved image (the `fetch` Command, issue 14),
// reassembles its chunks from Image/<camera>, checks their SHA-256 and writes the file
// (--output, default its own name in the current folder), replacing it atomically.

#include "ctl_client.hpp"
#include "ctl_options.hpp"

namespace fg::ctl {

int run_fetch(const Options& options, Client& client);

}  // namespace fg::ctl
