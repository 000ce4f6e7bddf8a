#include "tests/support/output_reader.hpp"

#include <poll.h>
#include <unistd.h>

namespace fg::test {

bool OutputReader::wait_for(const std::string& text, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (seen_.find(text, consumed_) == std::string::npos) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return false;
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
        char buf[4096];
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n <= 0) return false;  // the writer is gone (EIO on a pty)
        for (ssize_t i = 0; i < n; ++i) {
            if (buf[i] != '\r') seen_ += buf[i];  // a terminal writes "\r\n"
        }
    }
    consumed_ = seen_.find(text, consumed_) + text.size();
    return true;
}

bool type_line(int fd, const std::string& line) {
    const std::string s = line + "\n";
    return ::write(fd, s.data(), s.size()) == static_cast<ssize_t>(s.size());
}

}  // namespace fg::test
