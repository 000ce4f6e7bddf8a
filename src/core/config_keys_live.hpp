#pragma once
// The keys of issue 10 items 5-7: [clock] (when the wall clock is trusted),
// [metrics] (the Prometheus textfile) and [log] (the log level SIGHUP can change).
// Kept out of config_keys.cpp so the table there stays small.

#include <cstdint>
#include <vector>

#include "core/config.hpp"
#include "core/config_keys.hpp"

namespace fg::config {

/// [clock], [metrics] and [log], in documentation order.
std::vector<GlobalKey> live_keys();

}  // namespace fg::config

namespace fg {

/// [clock] earliest as days since 1970: the configured date, or the build date.
std::int64_t effective_earliest_day(const Config& c);

/// The build date (configure time, UTC) as days since 1970.
std::int64_t build_day();

}  // namespace fg
