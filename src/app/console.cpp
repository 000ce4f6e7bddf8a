#include "app/console.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <type_traits>

#include "core/console_grammar.hpp"
#include "core/file_listing.hpp"

namespace fg {

namespace {

constexpr std::size_t kMaxLine = 1024;
constexpr std::size_t kMaxQueuedOutput = 64 * 1024;
// A write no larger than this cannot block once poll says the pipe or pty is writable.
constexpr std::size_t kWriteChunk = 256;

// A closed fd 0 or 1 would be handed to the next open() (a pty, a socket) and then
// read as commands or written with answers: park /dev/null on it.
bool reserve_if_closed(int fd, int flags) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 || errno != EBADF) return false;
    const int null_fd = ::open("/dev/null", flags | O_CLOEXEC);
    if (null_fd >= 0 && null_fd != fd) {
        ::dup2(null_fd, fd);  // dup2 leaves fd without O_CLOEXEC, like an inherited stdin
        ::close(null_fd);
    } else if (null_fd == fd) {
        ::fcntl(fd, F_SETFD, 0);
    }
    return true;
}

// What stdin is, and whether the console may read it.
std::pair<bool, std::string> classify_stdin(bool was_closed) {
    if (was_closed) return {false, "stdin is closed"};
    struct stat st {};
    if (::fstat(0, &st) != 0) return {false, std::string("stdin: ") + std::strerror(errno)};
    if (::isatty(0)) return {true, "terminal"};
    if (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) return {true, "pipe"};
    if (S_ISREG(st.st_mode)) return {false, "stdin is a regular file"};
    if (S_ISCHR(st.st_mode)) return {false, "stdin is a device that is not a terminal"};
    return {false, "stdin is neither a terminal nor a pipe"};
}

int dup_cloexec(int fd) {
    return ::fcntl(fd, F_DUPFD_CLOEXEC, 3);
}

}  // namespace

ConsoleStdio Console::probe_stdio() {
    ConsoleStdio io;
    const bool stdin_closed = reserve_if_closed(0, O_RDONLY);
    const bool stdout_closed = reserve_if_closed(1, O_WRONLY);
    std::tie(io.input_usable, io.input_kind) = classify_stdin(stdin_closed);
    io.input_is_tty = io.input_usable && ::isatty(0);
    struct stat st {};
    if (stdout_closed || ::fstat(1, &st) != 0) {
        io.output = Output::None;
    } else if (S_ISREG(st.st_mode)) {
        io.output = Output::Direct;  // a file never blocks for long, and epoll refuses it
    } else {
        io.output = Output::Async;
    }
    return io;
}

Console::Console(boost::asio::io_context& io, const ConsoleStdio& stdio, Hooks hooks)
    : hooks_(std::move(hooks)), stdio_(stdio), in_(io), out_(io), splitter_(kMaxLine) {
    output_ = stdio_.output;
    if (output_ == Output::Direct) out_fd_ = 1;
    if (output_ != Output::Async) return;
    out_fd_ = dup_cloexec(1);
    if (out_fd_ < 0) {
        output_ = Output::None;
        return;
    }
    out_.assign(out_fd_);
}

Console::~Console() {
    stop();
}

bool Console::start() {
    if (!stdio_.input_usable) {
        spdlog::info("console off: {} (commands come over MQTT)", stdio_.input_kind);
        return false;
    }
    const int fd = dup_cloexec(0);
    if (fd < 0) {
        spdlog::warn("console off: cannot duplicate stdin: {}", std::strerror(errno));
        return false;
    }
    in_.assign(fd);
    // A closed reader must not kill the daemon (EPIPE instead), and a read from the
    // terminal while in the background must fail (EIO) rather than stop the daemon.
    std::signal(SIGPIPE, SIG_IGN);
    if (stdio_.input_is_tty) std::signal(SIGTTIN, SIG_IGN);
    reading_ = true;
    spdlog::info("console on stdin ({}): type 'help' for the commands", stdio_.input_kind);
    wait_readable();
    return true;
}

void Console::stop() {
    if (reading_) {
        reading_ = false;
        boost::system::error_code ec;
        in_.close(ec);
    }
    if (output_ == Output::Async && !pending_out_.empty()) {
        pollfd p{out_fd_, POLLOUT, 0};
        if (::poll(&p, 1, 0) == 1 && (p.revents & POLLOUT)) write_some(4096);
    }
}

void Console::wait_readable() {
    // Completion on the control thread; aborted when stop() closes the descriptor.
    in_.async_wait(boost::asio::posix::descriptor_base::wait_read,
                   [this](const boost::system::error_code& ec) {
                       if (!reading_) return;
                       if (ec) {
                           spdlog::warn("console off: waiting on stdin: {}", ec.message());
                           reading_ = false;
                           return;
                       }
                       on_readable();
                   });
}

void Console::on_readable() {
    char buf[1024];
    const ssize_t n = ::read(in_.native_handle(), buf, sizeof buf);
    if (n == 0) {
        spdlog::info("console off: end of input on stdin (the daemon keeps running)");
        return stop();
    }
    if (n < 0) {
        if (errno == EINTR || errno == EAGAIN) return wait_readable();
        spdlog::warn("console off: reading stdin: {}{}", std::strerror(errno),
                     errno == EIO ? " (running in the background of its terminal?)" : "");
        return stop();
    }
    const std::uint64_t overlong = splitter_.overlong_dropped();
    for (const std::string& line : splitter_.feed({buf, static_cast<std::size_t>(n)})) {
        handle_line(line);
        if (!reading_) return;  // quit
    }
    if (splitter_.overlong_dropped() != overlong) {
        say("error: line longer than " + std::to_string(kMaxLine) + " bytes ignored\n");
    }
    wait_readable();
}

void Console::handle_line(const std::string& line) {
    const ConsoleParse parsed = parse_console_line(line);
    if (const auto* e = std::get_if<ConsoleError>(&parsed)) {
        spdlog::info("console: refused: {}", e->message);
        return say("error: " + e->message + "\n");
    }
    std::visit(
        [this](const auto& c) {
            using T = std::decay_t<decltype(c)>;
            if constexpr (std::is_same_v<T, OperatorCommand>) {
                const CommandResult r = hooks_.execute(c);
                say(r.ok ? std::string("ok: ") + command_name(c) + "\n"
                         : std::string("error: ") + command_name(c) + ": " + r.error + "\n");
                if (r.listing) say(listing_text(*r.listing));
            } else if constexpr (std::is_same_v<T, console::Status>) {
                say(console_status_text(hooks_.status()));
            } else if constexpr (std::is_same_v<T, console::Help>) {
                say(console_help());
            } else if constexpr (std::is_same_v<T, console::Quit>) {
                spdlog::info("console: quit: shutting down as on SIGTERM");
                say("bye: shutting down\n");
                stop();
                hooks_.quit();
            }
        },
        std::get<ConsoleCommand>(parsed));
}

void Console::say(std::string text) {
    if (output_ == Output::None) return;
    if (pending_out_.size() + text.size() > kMaxQueuedOutput) {
        if (out_dropped_++ == 0) spdlog::warn("console: stdout is not being read; answers dropped");
        return;
    }
    pending_out_ += text;
    flush();
}

void Console::flush() {
    if (output_ == Output::Direct) {
        while (!pending_out_.empty()) {
            const std::size_t before = pending_out_.size();
            write_some(pending_out_.size());
            if (pending_out_.size() == before) break;
        }
        return;
    }
    if (output_ != Output::Async || writing_ || pending_out_.empty()) return;
    writing_ = true;
    // Completion on the control thread.
    out_.async_wait(boost::asio::posix::descriptor_base::wait_write,
                    [this](const boost::system::error_code& ec) {
                        writing_ = false;
                        if (ec == boost::asio::error::operation_aborted) return;
                        if (ec) {
                            output_ = Output::Direct;  // epoll refused it (e.g. /dev/null)
                        }
                        on_writable();
                    });
}

void Console::on_writable() {
    write_some(output_ == Output::Direct ? pending_out_.size() : kWriteChunk);
    flush();
}

void Console::write_some(std::size_t max_bytes) {
    const std::size_t len = std::min(max_bytes, pending_out_.size());
    const ssize_t n = ::write(out_fd_, pending_out_.data(), len);
    if (n > 0) {
        pending_out_.erase(0, static_cast<std::size_t>(n));
    } else if (n < 0 && errno != EINTR && errno != EAGAIN) {
        spdlog::warn("console: stdout: {}; answers off", std::strerror(errno));
        output_ = Output::None;
        pending_out_.clear();
    }
}

}  // namespace fg
