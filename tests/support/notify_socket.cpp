#include "tests/support/notify_socket.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace fg::test {

namespace {

std::vector<std::string> lines_of(const std::string& datagram) {
    std::vector<std::string> lines;
    std::istringstream in(datagram);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

}  // namespace

NotifySocket::NotifySocket(const std::filesystem::path& dir) : path_(dir / "notify.sock") {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    if (path_.string().size() >= sizeof addr.sun_path)
        throw std::runtime_error("notify socket path too long: " + path_.string());
    std::strcpy(addr.sun_path, path_.c_str());
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        const int e = errno;
        ::close(fd_);
        throw std::runtime_error("bind " + path_.string() + ": " + std::strerror(e));
    }
}

NotifySocket::~NotifySocket() {
    ::close(fd_);
    std::error_code ec;
    std::filesystem::remove(path_, ec);
}

std::optional<std::string> NotifySocket::receive(std::chrono::milliseconds timeout) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n < 0) return std::nullopt;
    received_.emplace_back(buf, static_cast<std::size_t>(n));
    return received_.back();
}

std::optional<std::string> NotifySocket::wait_for(const Pred& pred,
                                                  std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return std::nullopt;
        const auto d = receive(left);
        if (d && pred(*d)) return d;
    }
}

std::vector<std::string> NotifySocket::drain() {
    std::vector<std::string> out;
    while (auto d = receive(std::chrono::milliseconds(0)))
        out.push_back(*d);
    return out;
}

NotifySocket::Pred has_line(const std::string& assignment) {
    return [assignment](const std::string& d) {
        for (const auto& l : lines_of(d))
            if (l == assignment) return true;
        return false;
    };
}

NotifySocket::Pred has_line_starting(const std::string& prefix) {
    return [prefix](const std::string& d) {
        for (const auto& l : lines_of(d))
            if (l.rfind(prefix, 0) == 0) return true;
        return false;
    };
}

}  // namespace fg::test
