#pragma once
// spdlog set-up: one line per event worth knowing, on stderr.
//
// Two forms. On a terminal (or a file, a pipe): "2026-12-18T06:00:00.123 warn text".
// Under systemd, when stderr is the journal stream (JOURNAL_STREAM matches
// stderr's device and inode): "<4>text", the syslog priority prefix journald
// reads (sd-daemon(3)), and no timestamp, which journald adds itself. The
// prefix on our own stderr rather than spdlog's systemd_sink (sd_journal_send):
// journald already reads stderr, so one stream keeps our lines in order with
// whatever the libraries (Paho, Aravis, GLib) print there, and nothing is lost
// when the daemon dies between two writes. `journalctl -p warning -u firegimbal`
// then shows the warnings and errors only.

#include <string>

namespace fg {

enum class LogTarget { terminal, journal };

/// journal when stderr is the journal stream (io/journal_stream.hpp).
LogTarget detect_log_target();

/// level: trace|debug|info|warn|error|critical|off (validated by the CLI).
void setup_logging(const std::string& level, LogTarget target = detect_log_target());

/// What goes in front of a line written straight to stderr before or without the
/// logger (main's "configuration error" lines): "<3>" for the journal, else "".
std::string stderr_error_prefix();

}  // namespace fg
