#pragma once
// Test support: child processes, temporary folders and waiting on conditions.
// Black-box and integration tests start the real binaries with these.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fg::test {

/// A child process; killed (SIGKILL) and reaped on destruction if still running.
class Process {
  public:
    /// Starts argv[0] (a path) with stdout and stderr appended to `log_file` (or
    /// inherited when empty) and stdin from /dev/null. Throws on failure.
    static Process spawn(const std::vector<std::string>& argv,
                         const std::filesystem::path& log_file = {});

    /// Where a child's stdin and stdout go (spawn_with_stdio): a descriptor of the
    /// parent's (a pty's slave, a pipe's end, a file), duplicated onto 0 or 1, or
    /// kClosed: stdin closed, stdout to the log like stderr.
    struct Stdio {
        static constexpr int kClosed = -1;
        int in = kClosed;
        int out = kClosed;
    };
    /// Like spawn(), with stdin and stdout as `stdio` says; stderr goes to `log_file`
    /// (or is inherited when empty). The parent's descriptors stay open in the parent.
    static Process spawn_with_stdio(const std::vector<std::string>& argv, const Stdio& stdio,
                                    const std::filesystem::path& log_file = {});

    Process() = default;
    Process(Process&& other) noexcept;
    Process& operator=(Process&& other) noexcept;
    ~Process();

    pid_t pid() const { return pid_; }
    bool running();
    void signal(int sig);
    /// Waits for the exit; returns the exit code, 128 + signal when killed, or
    /// nullopt when still running after `timeout`.
    std::optional<int> wait_exit(std::chrono::milliseconds timeout);

  private:
    explicit Process(pid_t pid) : pid_(pid) {}
    void reap_or_kill();
    pid_t pid_ = -1;
    std::optional<int> status_;
};

/// Re-checks `condition` every few milliseconds until it holds or `timeout`
/// passes; for conditions with no event to wait on (a file appears, a port
/// listens). Returns whether it held.
bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout);

/// A fresh folder under /tmp, removed with everything in it on destruction.
class TempDir {
  public:
    explicit TempDir(const std::string& prefix = "fg-test");
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

std::string read_file(const std::filesystem::path& p);
void write_file(const std::filesystem::path& p, const std::string& content);

/// A TCP port on 127.0.0.1 that was free a moment ago.
int free_tcp_port();
/// Whether something accepts TCP connections on 127.0.0.1:port.
bool tcp_port_open(int port);

/// Path of a built program: FG_BIN_DIR/name.
std::string bin_path(const std::string& name);

}  // namespace fg::test
