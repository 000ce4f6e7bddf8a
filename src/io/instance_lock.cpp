#include "io/instance_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/posix_file.hpp"  // errno_text

namespace fg {

namespace {

namespace fs = std::filesystem;

// "12345\n" padded to a fixed width: rewriting it in place at a restart needs no new
// block, which a full disk would refuse.
constexpr std::size_t kPidWidth = 16;

std::optional<pid_t> pid_in_file(const fs::path& path) {
    std::ifstream in(path);
    long pid = 0;
    if (in >> pid && pid > 0) return static_cast<pid_t>(pid);
    return std::nullopt;
}

void write_pid(int fd) {
    char line[kPidWidth + 1];
    std::snprintf(line, sizeof line, "%-15ld\n", static_cast<long>(::getpid()));
    // Best effort: the lock is what counts; the pid is only for the message.
    if (::pwrite(fd, line, kPidWidth, 0) == static_cast<ssize_t>(kPidWidth))
        (void)::ftruncate(fd, kPidWidth);
}

/// "08:01:1234567" as /proc/locks prints a file's device and inode.
bool same_file(const std::string& field, const struct stat& st) {
    unsigned maj = 0, min = 0;
    unsigned long long ino = 0;
    if (std::sscanf(field.c_str(), "%x:%x:%llu", &maj, &min, &ino) != 3) return false;
    return maj == ::major(st.st_dev) && min == ::minor(st.st_dev) && ino == st.st_ino;
}

}  // namespace

InstanceLock::InstanceLock(const fs::path& folder) : path_(folder / kFileName) {
    fd_.reset(::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644));
    if (!fd_.valid())
        throw std::runtime_error("lock file " + path_.string() + ": " + errno_text(errno));
    if (::flock(fd_.get(), LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        if (err != EWOULDBLOCK)
            throw std::runtime_error("lock " + path_.string() + ": " + errno_text(err));
        auto pid = flock_holder(path_);
        if (!pid) pid = pid_in_file(path_);
        throw InstanceBusy("another firegimbal is running: " + path_.string() + " is locked by " +
                           holder_text(pid) + " (one daemon per storage root and outbox folder)");
    }
    write_pid(fd_.get());
}

std::optional<pid_t> flock_holder(const fs::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return std::nullopt;
    std::ifstream locks("/proc/locks");
    std::string line;
    while (std::getline(locks, line)) {
        // "1: FLOCK  ADVISORY  WRITE 12345 08:01:1234567 0 EOF"; waiters carry "->".
        std::istringstream in(line);
        std::string id, kind, mode, access, pid, file;
        if (!(in >> id >> kind)) continue;
        if (kind == "->") continue;  // a process waiting for the lock, not its holder
        if (!(in >> mode >> access >> pid >> file)) continue;
        if (kind != "FLOCK" || !same_file(file, st)) continue;
        const long n = std::strtol(pid.c_str(), nullptr, 10);
        if (n > 0) return static_cast<pid_t>(n);
    }
    return std::nullopt;
}

std::string holder_text(std::optional<pid_t> pid) {
    return pid ? "pid " + std::to_string(*pid) : "a process whose pid is unknown";
}

}  // namespace fg
