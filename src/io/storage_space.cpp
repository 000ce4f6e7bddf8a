#include "io/storage_space.hpp"

#include <sys/statvfs.h>

#include <cerrno>

#include "io/posix_file.hpp"  // errno_text

namespace fg {

std::optional<FilesystemSpace> filesystem_space(const std::filesystem::path& folder,
                                                std::string* error) {
    struct statvfs st {};
    if (::statvfs(folder.c_str(), &st) != 0) {
        if (error) *error = "statvfs " + folder.string() + ": " + errno_text(errno);
        return std::nullopt;
    }
    const std::uint64_t unit = st.f_frsize != 0 ? st.f_frsize : st.f_bsize;
    return FilesystemSpace{static_cast<std::uint64_t>(st.f_bavail) * unit,
                           static_cast<std::uint64_t>(st.f_blocks) * unit};
}

}  // namespace fg
