#include "io/atomic_writer.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2, RENAME_NOREPLACE (glibc 2.28+)
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>
#include <vector>

namespace fg {
namespace {

namespace fs = std::filesystem;

/// Owns a file descriptor; close() reports the error that a destructor would have to swallow.
class UniqueFd {
  public:
    explicit UniqueFd(int fd) : fd_(fd) {}
    ~UniqueFd() {
        if (fd_ >= 0) ::close(fd_);
    }
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;
    int get() const { return fd_; }
    bool valid() const { return fd_ >= 0; }
    int close() {
        int rc = ::close(std::exchange(fd_, -1));
        return rc;
    }

  private:
    int fd_;
};

std::string errno_text(int err) {
    return std::error_code(err, std::generic_category()).message();
}

WriteOutcome failure(const std::string& step, const fs::path& path, int err) {
    return {WriteStatus::Failed, step + " " + path.string() + ": " + errno_text(err)};
}

std::string write_all(int fd, std::span<const std::uint8_t> bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return errno_text(errno);
        }
        done += static_cast<std::size_t>(n);
    }
    return {};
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

int fsync_folder(const fs::path& folder) {
    UniqueFd dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (!dir.valid()) return errno;
    if (::fsync(dir.get()) != 0) return errno;
    return 0;
}

/// Writes and fsyncs the temp file; on failure the caller unlinks it.
WriteOutcome fill_temp(UniqueFd& fd, const fs::path& tmp, std::span<const std::uint8_t> bytes) {
    // mkstemp creates 0600; ground stations read these files under another user.
    if (::fchmod(fd.get(), 0644) != 0) return failure("chmod", tmp, errno);
    if (std::string err = write_all(fd.get(), bytes); !err.empty()) {
        return {WriteStatus::Failed, "write " + tmp.string() + ": " + err};
    }
    if (::fsync(fd.get()) != 0) return failure("fsync", tmp, errno);
    if (fd.close() != 0) return failure("close", tmp, errno);
    return {};
}

}  // namespace

bool is_temp_file_name(const std::string& name) {
    return name.size() > 5 && name.front() == '.' && name.ends_with(".tmp");
}

WriteOutcome write_file_atomically(const fs::path& final_path,
                                   std::span<const std::uint8_t> bytes) {
    const fs::path folder =
        final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return {WriteStatus::Failed, "create folder " + folder.string() + ": " + ec.message()};
    if (fs::exists(fs::symlink_status(final_path, ec))) {
        return {WriteStatus::Exists, "exists " + final_path.string() + ": " + errno_text(EEXIST)};
    }

    std::string pattern = (folder / ("." + final_path.filename().string() + ".XXXXXX.tmp"));
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    UniqueFd fd(::mkostemps(name.data(), 4, O_CLOEXEC));
    if (!fd.valid()) return failure("create temp file in", folder, errno);
    const fs::path tmp(name.data());

    WriteOutcome out = fill_temp(fd, tmp, bytes);
    if (out.ok()) {
        if (int err = link_no_replace(tmp, final_path); err != 0) {
            out = failure(err == EEXIST ? "exists" : "rename to", final_path, err);
            if (err == EEXIST) out.status = WriteStatus::Exists;
        }
    }
    if (!out.ok()) {
        ::unlink(tmp.c_str());
        return out;
    }
    if (int err = fsync_folder(folder); err != 0) return failure("fsync folder", folder, err);
    return out;
}

std::size_t remove_stale_temp_files(const fs::path& root) {
    std::size_t removed = 0;
    std::error_code ec;
    auto sweep = [&](const fs::path& folder) {
        std::error_code it_ec;
        for (const auto& entry : fs::directory_iterator(folder, it_ec)) {
            std::error_code e;
            if (entry.is_regular_file(e) && is_temp_file_name(entry.path().filename().string()) &&
                fs::remove(entry.path(), e)) {
                ++removed;
            }
        }
    };
    if (!fs::is_directory(root, ec)) return 0;
    sweep(root);
    for (const auto& entry : fs::directory_iterator(root, ec)) {
        std::error_code e;
        if (entry.is_directory(e) && !entry.is_symlink(e)) sweep(entry.path());
    }
    return removed;
}

}  // namespace fg
