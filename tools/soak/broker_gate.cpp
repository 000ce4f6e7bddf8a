#include "tools/soak/broker_gate.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <list>
#include <stdexcept>
#include <string>
#include <vector>

namespace fg::soak {

namespace {

sockaddr_in loopback(int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return a;
}

int connect_to(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return -1;
    const sockaddr_in a = loopback(port);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

// Writes all of it (blocking): false when the peer is gone.
bool send_all(int fd, const char* p, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return false;
        p += w;
        n -= static_cast<std::size_t>(w);
    }
    return true;
}

// Moves what `from` has to `to`: false on EOF or an error of either side.
bool pump(int from, int to) {
    char buf[16384];
    const ssize_t r = ::recv(from, buf, sizeof buf, 0);
    if (r < 0 && errno == EINTR) return true;
    if (r <= 0) return false;
    return send_all(to, buf, static_cast<std::size_t>(r));
}

struct Link {
    int daemon = -1;
    int broker = -1;
};

}  // namespace

BrokerGate::BrokerGate(int broker_port) : broker_port_(broker_port) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a = loopback(0);
    socklen_t len = sizeof a;
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listen_fd_, 16) != 0 ||
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
        throw std::runtime_error(std::string("broker gate: cannot listen on 127.0.0.1: ") +
                                 std::strerror(errno));
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { run(); });
}

BrokerGate::~BrokerGate() {
    stop_ = true;
    thread_.join();
    ::close(listen_fd_);
}

void BrokerGate::run() {
    std::list<Link> links;
    while (!stop_) {
        const bool held = held_;
        std::vector<pollfd> fds{{listen_fd_, static_cast<short>(held ? 0 : POLLIN), 0}};
        for (const auto& l : links) {
            fds.push_back({l.daemon, static_cast<short>(held ? 0 : POLLIN), 0});
            fds.push_back({l.broker, POLLIN, 0});
        }
        if (::poll(fds.data(), fds.size(), 50) <= 0) continue;
        std::size_t i = 1;
        for (auto it = links.begin(); it != links.end(); i += 2) {
            const short dr = fds[i].revents, br = fds[i + 1].revents;
            bool alive = true;
            if (dr & (POLLIN | POLLHUP | POLLERR)) alive = pump(it->daemon, it->broker);
            if (alive && (br & (POLLIN | POLLHUP | POLLERR))) alive = pump(it->broker, it->daemon);
            if (alive) {
                ++it;
                continue;
            }
            ::close(it->daemon);
            ::close(it->broker);
            it = links.erase(it);
        }
        // Last: the links above are exactly the ones fds[] was built for.
        if (fds[0].revents & POLLIN) {
            const int d = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
            if (d >= 0) ++accepted_;
            const int b = d < 0 ? -1 : connect_to(broker_port_);
            if (b >= 0) {
                links.push_back({d, b});
            } else if (d >= 0) {
                ::close(d);  // the broker is down: the daemon sees a refused connection
            }
        }
    }
    for (const auto& l : links) {
        ::close(l.daemon);
        ::close(l.broker);
    }
}

}  // namespace fg::soak
