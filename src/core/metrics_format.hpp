#pragma once
// Status as Prometheus text exposition format (version 0.0.4), for
// node_exporter's textfile collector (issue 10 item 7). Every sample carries a
// `tower` label; counters are `firegimbal_<name>_total`, gauges have no suffix
// but their unit (`_seconds`, `_bytes`, `_degrees`). Each family has its
// `# HELP` and `# TYPE` line. docs/operations.md "Metrics for fleets" lists them.
//
// Pure: the app writes the text (io/metrics_textfile).

#include <string>

#include "core/messages.hpp"

namespace fg {

/// The whole file, ending in a newline.
std::string prometheus_text(const StatusReport& s);

}  // namespace fg
