#include "io/posix_file.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2, RENAME_NOREPLACE (glibc 2.28+)
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <system_error>
#include <vector>

#include "io/unique_fd.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;

WriteOutcome failure(const std::string& step, const fs::path& path, int err) {
    return {WriteStatus::Failed, step + " " + path.string() + ": " + errno_text(err), {}, err};
}

/// Publishes `tmp` as `final_path` unless that exists: EEXIST is reported, never replaced.
int link_no_replace(const fs::path& tmp, const fs::path& final_path) {
    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, final_path.c_str(), RENAME_NOREPLACE) == 0) {
        return 0;
    }
    if (errno != EINVAL && errno != ENOSYS) return errno;
    // Filesystem without RENAME_NOREPLACE: link() is just as atomic and also refuses to replace.
    if (::link(tmp.c_str(), final_path.c_str()) != 0) return errno;
    ::unlink(tmp.c_str());
    return 0;
}

int publish(const DurableTarget& t, const fs::path& tmp) {
    if (!t.replace) return link_no_replace(tmp, t.final_path);
    return ::rename(tmp.c_str(), t.final_path.c_str()) == 0 ? 0 : errno;
}

/// Opens the temp file for target; sets tmp to its name.
UniqueFd open_temp(const DurableTarget& t, const fs::path& folder, fs::path& tmp) {
    if (!t.unique_temp) {
        tmp = t.final_path;
        tmp += ".tmp";
        return UniqueFd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, t.mode));
    }
    const std::string pattern = folder / ("." + t.final_path.filename().string() + ".XXXXXX.tmp");
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    UniqueFd fd(::mkostemps(name.data(), 4, O_CLOEXEC));
    tmp = name.data();
    return fd;
}

/// Writes and fsyncs the temp file; on failure the caller unlinks it.
WriteOutcome fill_temp(const FileOps& ops, UniqueFd& fd, const fs::path& tmp, mode_t mode,
                       std::span<const std::uint8_t> bytes) {
    // mkstemp creates 0600; ground stations read image files under another user.
    if (::fchmod(fd.get(), mode) != 0) return failure("chmod", tmp, errno);
    if (int err = write_all(ops, fd.get(), bytes); err != 0) return failure("write", tmp, err);
    if (ops.fsync(fd.get()) != 0) return failure("fsync", tmp, errno);
    if (int err = fd.close(); err != 0) return failure("close", tmp, err);
    return {};
}

}  // namespace

const FileOps& FileOps::system() {
    static const FileOps ops{::write, ::fsync, ::fdatasync};
    return ops;
}

bool still_at_path(int fd, const std::filesystem::path& path) {
    struct stat open_file {};
    struct stat named {};
    if (::fstat(fd, &open_file) != 0 || ::stat(path.c_str(), &named) != 0) return false;
    return open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

std::string errno_text(int err) {
    return std::error_code(err, std::generic_category()).message();
}

int write_all(const FileOps& ops, int fd, std::span<const std::uint8_t> bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ops.write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return errno;
        if (n == 0) return EIO;  // no progress and no error: do not spin
        done += static_cast<std::size_t>(n);
    }
    return 0;
}

int write_all(const FileOps& ops, int fd, std::string_view bytes) {
    return write_all(ops, fd,
                     std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

int fsync_folder(const FileOps& ops, const fs::path& folder) {
    UniqueFd dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (!dir.valid()) return errno;
    return ops.fsync(dir.get()) == 0 ? 0 : errno;
}

std::pair<std::string, std::string> create_folders(const FileOps& ops, const fs::path& folder) {
    std::error_code ec;
    std::vector<fs::path> missing;  // deepest first
    for (fs::path p = folder; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path()) break;
    }
    if (missing.empty()) return {};
    fs::create_directories(folder, ec);
    if (ec) return {"create folder " + folder.string() + ": " + ec.message(), {}};
    std::string warning;
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        const fs::path parent = it->parent_path().empty() ? fs::path(".") : it->parent_path();
        if (int err = fsync_folder(ops, parent); err != 0 && warning.empty())
            warning = "fsync folder " + parent.string() + ": " + errno_text(err);
    }
    return {{}, warning};
}

WriteOutcome write_file_durably(const DurableTarget& t, std::span<const std::uint8_t> bytes,
                                const FileOps& ops) {
    const fs::path folder =
        t.final_path.parent_path().empty() ? fs::path(".") : t.final_path.parent_path();
    auto [folder_error, folder_warning] = create_folders(ops, folder);
    if (!folder_error.empty()) return {WriteStatus::Failed, folder_error, {}, 0};
    std::error_code ec;
    if (!t.replace && fs::exists(fs::symlink_status(t.final_path, ec))) {
        return {WriteStatus::Exists,
                "exists " + t.final_path.string() + ": " + errno_text(EEXIST),
                {},
                EEXIST};
    }
    fs::path tmp;
    UniqueFd fd = open_temp(t, folder, tmp);
    if (!fd.valid()) return failure("create temp file in", folder, errno);

    WriteOutcome out = fill_temp(ops, fd, tmp, t.mode, bytes);
    if (out.ok()) {
        if (int err = publish(t, tmp); err != 0) {
            out = failure(err == EEXIST ? "exists" : "rename to", t.final_path, err);
            if (err == EEXIST) out.status = WriteStatus::Exists;
        }
    }
    if (!out.ok()) {
        ::unlink(tmp.c_str());
        return out;
    }
    // The file is in place and complete: a folder fsync failure only risks its entry on a
    // power cut, so it is a saved file plus a warning, not a failed save.
    out.warning = std::move(folder_warning);
    if (int err = fsync_folder(ops, folder); err != 0)
        out.warning = "fsync folder " + folder.string() + ": " + errno_text(err);
    return out;
}

std::string readable_by_others_warning(const fs::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return {};
    if ((st.st_mode & (S_IRGRP | S_IROTH)) == 0) return {};
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    return path.string() + " is readable by " +
           ((st.st_mode & S_IROTH) != 0 ? "every user" : "its group") + " (mode " + mode +
           "): make it 0600 (chmod 600 " + path.string() + ")";
}

}  // namespace fg
