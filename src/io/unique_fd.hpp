#pragma once
// Owns one POSIX file descriptor (RAII, move-only), like libcamera's UniqueFD.
// The destructor closes and must swallow close()'s error; code that needs it
// (a file whose last write only fails at close) calls close() itself.
// Header-only, so the simulator (sim/pty) shares it without linking io.
//
// Threads: no shared state; one owner at a time.

#include <unistd.h>

#include <cerrno>
#include <utility>

namespace fg {

class UniqueFd {
  public:
    UniqueFd() = default;
    explicit UniqueFd(int fd) : fd_(fd) {}
    ~UniqueFd() { reset(); }
    UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
    UniqueFd& operator=(UniqueFd&& other) noexcept {
        if (this != &other) reset(other.release());
        return *this;
    }
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;

    int get() const { return fd_; }
    bool valid() const { return fd_ >= 0; }
    /// Gives up ownership without closing.
    int release() { return std::exchange(fd_, -1); }
    /// Closes the current descriptor (ignoring its error) and owns `fd`.
    void reset(int fd = -1) {
        const int old = std::exchange(fd_, fd);
        if (old >= 0 && old != fd) ::close(old);
    }
    /// Closes now; returns 0 or the errno of close(). Invalid afterwards.
    int close() {
        const int old = release();
        if (old < 0) return 0;
        return ::close(old) == 0 ? 0 : errno;
    }

  private:
    int fd_ = -1;
};

}  // namespace fg
