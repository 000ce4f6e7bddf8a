#pragma once
// One daemon per storage root, outbox folder and serial port (issue 10 item 2):
// a second one would delete the first one's temp files at start-up, rewrite
// its outbox journal under it and drive the same motor.
//
// InstanceLock holds an exclusive flock(2) on a lock file (".firegimbal.lock"
// in the folder) for as long as it lives, and writes the holder's pid into it
// so the one refused can say who has it. The file is left in place at exit (a
// restart on a full disk then only overwrites its few bytes); the lock itself
// goes with the process, also on a crash or SIGKILL.
//
// The pid of a holder comes from /proc/locks (the kernel's own record, also
// for a serial device that cannot hold a pid), else from the lock file.
//
// Threads: construct and destroy on the control thread at start-up and exit.
// Errors: InstanceBusy (exit 75, EX_TEMPFAIL: try again once the other one is
// gone) names the file and the pid; std::runtime_error when the file cannot be
// created or locked for another reason.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "io/posix_file.hpp"
#include "io/unique_fd.hpp"

namespace fg {

/// Another process holds the lock (exit code 75, EX_TEMPFAIL).
class InstanceBusy : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class InstanceLock {
  public:
    static constexpr const char* kFileName = ".firegimbal.lock";

    /// Locks `folder`/.firegimbal.lock (creating it). Throws InstanceBusy or runtime_error.
    explicit InstanceLock(const std::filesystem::path& folder);
    InstanceLock(InstanceLock&&) noexcept = default;
    InstanceLock& operator=(InstanceLock&&) noexcept = default;

    const std::filesystem::path& path() const { return path_; }
    /// The lock file was deleted or replaced under us (its folder removed): the lock
    /// then guards nothing a second daemon would see; take a new one.
    bool lost() const { return !still_at_path(fd_.get(), path_); }

  private:
    std::filesystem::path path_;
    UniqueFd fd_;
};

/// The pid holding a flock on the file at `path` (links followed), from /proc/locks.
std::optional<pid_t> flock_holder(const std::filesystem::path& path);

/// "pid 1234", or "a process whose pid is unknown" when nullopt.
std::string holder_text(std::optional<pid_t> pid);

}  // namespace fg
