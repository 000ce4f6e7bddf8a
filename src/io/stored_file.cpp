#include "io/stored_file.hpp"

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "core/sha256.hpp"
#include "io/posix_file.hpp"

namespace fg {

namespace {

// glibc 2.36 (Debian 12) has no openat2 wrapper.
int openat2_beneath(int dir_fd, const char* path) {
    open_how how{};
    how.flags = O_RDONLY | O_CLOEXEC | O_NOCTTY;
    how.resolve = RESOLVE_BENEATH | RESOLVE_NO_SYMLINKS | RESOLVE_NO_MAGICLINKS;
    return static_cast<int>(::syscall(SYS_openat2, dir_fd, path, &how, sizeof how));
}

std::string open_error(const std::string& relative, int err) {
    const std::string name = "\"" + relative + "\"";
    switch (err) {
        case ENOENT:
            return name + ": no such file under the storage root";
        case ELOOP:
            return name +
                   " is or passes through a symbolic link: refused (only files saved "
                   "under the storage root are sent)";
        case EXDEV:
            return name + " leads outside the storage root: refused";
        default:
            return name + ": " + errno_text(err);
    }
}

}  // namespace

std::variant<StoredFile, std::string> open_stored_file(const std::filesystem::path& root,
                                                       const std::string& relative) {
    UniqueFd dir(::open(root.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC));
    if (!dir.valid()) return "storage root " + root.string() + ": " + errno_text(errno);
    UniqueFd fd(openat2_beneath(dir.get(), relative.c_str()));
    if (!fd.valid()) return open_error(relative, errno);
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) return "\"" + relative + "\": " + errno_text(errno);
    if (!S_ISREG(st.st_mode)) return "\"" + relative + "\" is not a regular file: refused";
    return StoredFile{std::move(fd), static_cast<std::uint64_t>(st.st_size)};
}

StoredRead read_stored_range(const StoredFile& file, std::uint64_t offset, std::uint64_t size) {
    StoredRead r{std::string(size, '\0'), {}};
    std::uint64_t got = 0;
    while (got < size) {
        const ssize_t n = ::pread(file.fd.get(), r.bytes.data() + got, size - got,
                                  static_cast<off_t>(offset + got));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return {{}, "read: " + errno_text(errno)};
        if (n == 0) break;  // the file is shorter than when it was queued
        got += static_cast<std::uint64_t>(n);
    }
    r.bytes.resize(got);
    return r;
}

StoredRead sha256_of_stored(const StoredFile& file) {
    constexpr std::uint64_t kPiece = 1 << 20;
    Sha256 hash;
    for (std::uint64_t at = 0; at < file.size; at += kPiece) {
        const std::uint64_t want = std::min(kPiece, file.size - at);
        StoredRead piece = read_stored_range(file, at, want);
        if (!piece.error.empty()) return piece;
        if (piece.bytes.size() != want) return {{}, "the file shrank while it was read"};
        hash.update(piece.bytes);
    }
    return {hash.hex_digest(), {}};
}

}  // namespace fg
