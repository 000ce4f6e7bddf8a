#include "io/storage_space.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>

#include "io/posix_file.hpp"  // errno_text

namespace fg {

bool accepts_writes(const std::filesystem::path& folder) {
    const std::filesystem::path probe = folder / ".firegimbal.write-check";
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) return errno != EROFS;
    ::close(fd);
    ::unlink(probe.c_str());
    return true;
}

std::optional<FilesystemSpace> filesystem_space(const std::filesystem::path& folder,
                                                std::string* error) {
    struct statvfs st {};
    if (::statvfs(folder.c_str(), &st) != 0) {
        if (error) *error = "statvfs " + folder.string() + ": " + errno_text(errno);
        return std::nullopt;
    }
    const std::uint64_t unit = st.f_frsize != 0 ? st.f_frsize : st.f_bsize;
    return FilesystemSpace{static_cast<std::uint64_t>(st.f_bavail) * unit,
                           static_cast<std::uint64_t>(st.f_blocks) * unit,
                           (st.f_flag & ST_RDONLY) != 0};
}

}  // namespace fg
