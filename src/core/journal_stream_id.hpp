#pragma once
// systemd's JOURNAL_STREAM variable: "<device>:<inode>" (decimal) of the
// stream socket it connected to the service's stdout/stderr. A program's
// stderr goes to journald only when its own fstat() shows that same device and
// inode: the variable alone is inherited by children whose stderr was
// redirected elsewhere (systemd.exec(5), "JOURNAL_STREAM"). Pure.

#include <cstdint>
#include <optional>
#include <string_view>

namespace fg {

struct JournalStreamId {
    std::uint64_t device = 0;
    std::uint64_t inode = 0;
    bool operator==(const JournalStreamId&) const = default;
};

/// nullopt for anything but two decimal numbers separated by one ':'.
std::optional<JournalStreamId> parse_journal_stream(std::string_view value);

}  // namespace fg
