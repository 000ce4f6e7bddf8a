#include "io/journal_stream.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include "core/journal_stream_id.hpp"

namespace fg {

bool fd_is_journal_stream(int fd, std::optional<std::string_view> journal_stream) {
    if (!journal_stream) return false;
    const auto id = parse_journal_stream(*journal_stream);
    struct stat st {};
    if (!id || ::fstat(fd, &st) != 0) return false;
    return static_cast<std::uint64_t>(st.st_dev) == id->device &&
           static_cast<std::uint64_t>(st.st_ino) == id->inode;
}

bool stderr_is_journal_stream() {
    const char* value = std::getenv("JOURNAL_STREAM");
    return fd_is_journal_stream(STDERR_FILENO,
                                value ? std::optional<std::string_view>(value) : std::nullopt);
}

}  // namespace fg
