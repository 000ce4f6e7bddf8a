#include "sim/pty.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <system_error>

namespace fg {

namespace {

[[noreturn]] void throw_errno(const std::string& what) {
    throw std::system_error(errno, std::generic_category(), what);
}

void make_raw(int fd, const std::string& path) {
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) throw_errno("tcgetattr " + path);
    ::cfmakeraw(&tio);
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) throw_errno("tcsetattr " + path);
}

}  // namespace

Pty::Pty(std::string link_path) : link_path_(std::move(link_path)) {
    master_ = UniqueFd(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
    if (master_.get() < 0) throw_errno("posix_openpt");
    if (::grantpt(master_.get()) != 0) throw_errno("grantpt");
    if (::unlockpt(master_.get()) != 0) throw_errno("unlockpt");
    std::array<char, 128> name{};
    if (::ptsname_r(master_.get(), name.data(), name.size()) != 0) throw_errno("ptsname");
    slave_path_ = name.data();

    slave_ = UniqueFd(::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC));
    if (slave_.get() < 0) throw_errno("open " + slave_path_);
    make_raw(slave_.get(), slave_path_);

    const int flags = ::fcntl(master_.get(), F_GETFL);
    if (flags < 0 || ::fcntl(master_.get(), F_SETFL, flags | O_NONBLOCK) != 0) {
        throw_errno("fcntl O_NONBLOCK on the pty master");
    }
    if (!link_path_.empty()) place_link();
}

Pty::~Pty() {
    remove_link();
}

void Pty::place_link() {
    // symlink() will not replace an existing file; rename() replaces atomically, so a
    // client never sees the path missing while a stale link is swapped for this one.
    const std::string tmp = link_path_ + ".tmp." + std::to_string(::getpid());
    ::unlink(tmp.c_str());
    if (::symlink(slave_path_.c_str(), tmp.c_str()) != 0) throw_errno("symlink " + tmp);
    if (::rename(tmp.c_str(), link_path_.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw std::system_error(err, std::generic_category(), "rename to " + link_path_);
    }
}

void Pty::remove_link() noexcept {
    if (link_path_.empty()) return;
    // Only our own link: a newer simulator may have taken the path over.
    std::array<char, 256> target{};
    const ssize_t n = ::readlink(link_path_.c_str(), target.data(), target.size() - 1);
    if (n > 0 && std::string(target.data(), static_cast<std::size_t>(n)) == slave_path_) {
        ::unlink(link_path_.c_str());
    }
}

std::size_t Pty::write_or_drop(std::string_view bytes) {
    const ssize_t n = ::write(master_.get(), bytes.data(), bytes.size());
    return n > 0 ? static_cast<std::size_t>(n) : 0;  // EAGAIN (queue full): dropped
}

}  // namespace fg
