#pragma once
// Test support: the service manager's side of sd_notify(3). Binds an AF_UNIX
// datagram socket in a folder; a daemon started with NOTIFY_SOCKET = path()
// sends its READY=1, STATUS=, WATCHDOG=1 and STOPPING=1 here, one datagram per
// sd_notify() call, as it would to systemd.
//
//   NotifySocket notify(dir.path());
//   ScopedEnv env("NOTIFY_SOCKET", notify.path().string());
//   tower.start();
//   auto ready = notify.wait_for(has("READY=1"), 20s);

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fg::test {

class NotifySocket {
  public:
    using Pred = std::function<bool(const std::string& datagram)>;

    /// Binds `<dir>/notify.sock`; throws on failure.
    explicit NotifySocket(const std::filesystem::path& dir);
    ~NotifySocket();
    NotifySocket(const NotifySocket&) = delete;
    NotifySocket& operator=(const NotifySocket&) = delete;

    const std::filesystem::path& path() const { return path_; }

    /// The next datagram, waiting at most `timeout` (nullopt: none came).
    std::optional<std::string> receive(std::chrono::milliseconds timeout);
    /// Receives until a datagram satisfies pred; returns it (nullopt on timeout). Every
    /// datagram received on the way is kept in received().
    std::optional<std::string> wait_for(const Pred& pred, std::chrono::milliseconds timeout);
    /// Everything already queued, without waiting.
    std::vector<std::string> drain();
    /// Every datagram received so far, oldest first.
    const std::vector<std::string>& received() const { return received_; }

  private:
    std::filesystem::path path_;
    int fd_ = -1;
    std::vector<std::string> received_;
};

/// A predicate: the datagram has `assignment` as one of its lines ("READY=1", "WATCHDOG=1").
NotifySocket::Pred has_line(const std::string& assignment);
/// A predicate: a line of the datagram starts with `prefix` ("STATUS=").
NotifySocket::Pred has_line_starting(const std::string& prefix);

}  // namespace fg::test
