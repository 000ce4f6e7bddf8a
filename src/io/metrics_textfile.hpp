#pragma once
// Writes the Prometheus text (core/metrics_format) for node_exporter's textfile
// collector (issue 10 item 7): to a temp file in the same folder, fsynced, then
// renamed over PATH (io/posix_file's durable write), so the collector never
// reads half a file. The temp file's name ends in ".tmp", which the collector
// ignores (it reads only "*.prom").
//
// Threads: a free function; the daemon calls it on the control thread.

#include <filesystem>
#include <string>

namespace fg {

/// Replaces `path` with `text`; returns the error naming the step and path, empty on success.
std::string write_metrics_textfile(const std::filesystem::path& path, const std::string& text);

}  // namespace fg
