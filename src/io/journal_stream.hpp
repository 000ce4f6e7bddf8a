#pragma once
// Whether a file descriptor (stderr) is connected to journald: JOURNAL_STREAM
// names the stream systemd connected, and fstat() of the descriptor must show
// the same device and inode (core/journal_stream_id.hpp says why).

#include <optional>
#include <string_view>

namespace fg {

/// `journal_stream`: the variable's value (nullopt: unset).
bool fd_is_journal_stream(int fd, std::optional<std::string_view> journal_stream);

/// fd_is_journal_stream(STDERR_FILENO, getenv("JOURNAL_STREAM")).
bool stderr_is_journal_stream();

}  // namespace fg
