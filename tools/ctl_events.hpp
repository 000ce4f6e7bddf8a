#pragma once
// `events`: follow the tower's CamEvents, one line each, until interrupted
// (or --count N).

#include <string>

#include "ctl_client.hpp"
#include "ctl_options.hpp"

namespace fg::ctl {

int run_events(const Options& options, Client& client);

/// One CamEvent as one line for people:
/// "2025-12-12T20:40:00.123Z RGB heading 123.4 cycle 17 RGB/1765572000123.jxl 2056x2464 812345 B"
std::string format_event(const std::string& event_json);

}  // namespace fg::ctl
