#include "io/serial_link.hpp"

#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <cerrno>
#include <cstring>
#include <deque>
#include <optional>
#include <vector>

#include "core/line_splitter.hpp"
#include "io/instance_lock.hpp"  // flock_holder, holder_text

namespace fg {

namespace asio = boost::asio;
using boost::system::error_code;

struct SerialLink::Impl {
    Impl(asio::io_context& io, SerialSettings s, Handlers h)
        : settings(std::move(s)), handlers(std::move(h)), port(io), reopen_timer(io) {}

    void try_open();
    bool open_port(std::string& reason);
    bool claim_port(std::string& reason);
    void schedule_reopen();
    void read_next();
    void on_bytes(std::string_view bytes);
    void write_next();
    void fail(const std::string& what, const error_code& ec);
    void report(bool open_now, const std::string& reason);
    void close_port();
    /// reopen_min, but never 0: a zero backoff would spin on a missing device.
    std::chrono::milliseconds first_backoff() const {
        return std::max(settings.reopen_min, std::chrono::milliseconds(1));
    }

    SerialSettings settings;
    Handlers handlers;
    asio::serial_port port;
    asio::steady_timer reopen_timer;
    std::optional<LineSplitter> splitter;
    std::array<char, 1024> buf{};
    std::deque<std::string> writes;  // front() is in flight while writing
    bool writing = false;
    bool running = false;
    bool synced = false;           // saw the first '\n' since the open
    std::uint64_t generation = 0;  // bumped on each open: completions of an old port are stale
    std::chrono::milliseconds backoff{0};
    std::optional<std::pair<bool, std::string>> reported;  // last on_state call
    std::optional<std::string> held_elsewhere;             // the last open found the port in use
    bool exclusive = false;  // we set TIOCEXCL on the open port (cleared again at close)
    std::atomic<bool> open{false};
    std::atomic<std::uint64_t> opens{0};
    std::atomic<std::uint64_t> dropped{0};
    std::atomic<std::uint64_t> overlong{0};
    /// Handlers hold a weak_ptr: a completion queued before destruction finds it expired.
    std::shared_ptr<int> alive = std::make_shared<int>(0);
};

SerialLink::SerialLink(asio::io_context& io, SerialSettings settings, Handlers handlers)
    : impl_(std::make_unique<Impl>(io, std::move(settings), std::move(handlers))) {}

SerialLink::~SerialLink() {
    impl_->handlers = {};  // no callbacks from a dying object
    stop();
}

void SerialLink::start() {
    if (impl_->running) return;
    impl_->running = true;
    impl_->backoff = impl_->first_backoff();
    impl_->try_open();
}

std::optional<std::string> SerialLink::send(std::string line) {
    Impl& d = *impl_;
    if (!d.open) {
        d.dropped.fetch_add(1);
        std::string why = d.running ? "not open yet" : "stopped";
        if (d.reported && !d.reported->first && !d.reported->second.empty()) {
            why = d.reported->second;
        }
        return "serial " + d.settings.device + " closed (" + why + "): '" + line + "' not sent";
    }
    d.writes.push_back(std::move(line) + "\n");
    if (!d.writing) d.write_next();
    return std::nullopt;
}

void SerialLink::stop() {
    Impl& d = *impl_;
    if (!d.running) return;
    d.running = false;
    d.reopen_timer.cancel();
    const bool was_open = d.open;
    d.close_port();
    if (was_open) d.report(false, "stopped");
}

bool SerialLink::is_open() const {
    return impl_->open;
}

std::uint64_t SerialLink::reopen_count() const {
    const std::uint64_t n = impl_->opens;
    return n > 0 ? n - 1 : 0;
}

std::uint64_t SerialLink::commands_dropped() const {
    return impl_->dropped;
}

std::optional<std::string> SerialLink::held_elsewhere() const {
    return impl_->held_elsewhere;
}

std::uint64_t SerialLink::overlong_lines() const {
    return impl_->overlong;
}

// --- opening and reopening -------------------------------------------------------------

void SerialLink::Impl::try_open() {
    std::string reason;
    if (!open_port(reason)) {
        report(false, reason);
        schedule_reopen();
        return;
    }
    open = true;
    ++generation;
    opens.fetch_add(1);
    backoff = first_backoff();
    splitter.emplace();
    synced = false;
    report(true, "");
    read_next();
}

bool SerialLink::Impl::open_port(std::string& reason) {
    error_code ec;
    // The path is opened anew each time, so a by-id or --link symlink that now points to
    // a different /dev node (after an unplug or a simulator restart) is followed.
    held_elsewhere.reset();
    port.open(settings.device, ec);
    if (ec == boost::system::errc::device_or_resource_busy) {  // TIOCEXCL of another process
        reason = "open " + settings.device + ": in use by " +
                 holder_text(flock_holder(settings.device)) + " (" + ec.message() + ")";
        held_elsewhere = reason;
        return false;
    }
    if (!ec && !claim_port(reason)) {
        close_port();
        return false;
    }
    if (!ec) port.set_option(asio::serial_port_base::baud_rate(settings.baud), ec);
    if (!ec && ::tcflush(port.native_handle(), TCIFLUSH) != 0) {
        ec = error_code(errno, boost::system::system_category());
    }
    if (!ec) return true;
    reason = "open " + settings.device + ": " + ec.message();
    close_port();
    return false;
}

// One daemon per port: an exclusive flock (which binds root too) and TIOCEXCL (so
// other openers, even ones that do not flock, get EBUSY unless they are root).
bool SerialLink::Impl::claim_port(std::string& reason) {
    const int fd = port.native_handle();
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        if (errno != EWOULDBLOCK) return true;  // a device without flock support: go on
        reason =
            "open " + settings.device + ": in use by " + holder_text(flock_holder(settings.device));
        held_elsewhere = reason;
        return false;
    }
    exclusive = ::ioctl(fd, TIOCEXCL) == 0;  // best effort: not every device is a tty
    return true;
}

void SerialLink::Impl::schedule_reopen() {
    reopen_timer.expires_after(backoff);
    backoff = std::max(first_backoff(), std::min(backoff * 2, settings.reopen_max));
    reopen_timer.async_wait([this, a = std::weak_ptr<int>(alive)](const error_code& ec) {
        // io_context thread.
        if (a.expired() || ec || !running) return;
        try_open();
    });
}

void SerialLink::Impl::close_port() {
    open = false;
    error_code ignored;
    // TIOCEXCL outlives this descriptor while anyone else holds the tty (a pty's other
    // side, a getty): clear it, or our own reopen would be refused with EBUSY.
    if (exclusive && port.is_open()) ::ioctl(port.native_handle(), TIOCNXCL);
    exclusive = false;
    port.close(ignored);  // completes pending reads/writes with operation_aborted
    writing = false;
    dropped.fetch_add(writes.size());
    writes.clear();
}

void SerialLink::Impl::fail(const std::string& what, const error_code& ec) {
    close_port();
    report(false, what + " " + settings.device + ": " + ec.message());
    backoff = first_backoff();
    if (running) schedule_reopen();
}

/// on_state only on a change of state or reason, so a device missing for an hour is one call.
void SerialLink::Impl::report(bool open_now, const std::string& reason) {
    auto state = std::make_pair(open_now, reason);
    if (reported == state) return;
    reported = std::move(state);
    if (handlers.on_state) handlers.on_state(open_now, reason);
}

// --- reading and writing ---------------------------------------------------------------

void SerialLink::Impl::read_next() {
    port.async_read_some(asio::buffer(buf), [this, a = std::weak_ptr<int>(alive), gen = generation](
                                                const error_code& ec, std::size_t n) {
        // io_context thread.
        if (a.expired() || ec == asio::error::operation_aborted || !open || gen != generation)
            return;
        if (ec) return fail("read", ec);  // EOF, EIO after an unplug, ...
        on_bytes(std::string_view(buf.data(), n));
        if (open) read_next();  // on_line may have stopped the link
    });
}

void SerialLink::Impl::on_bytes(std::string_view bytes) {
    if (!synced) {
        // The first bytes after an open may be the tail of a line whose head was
        // flushed or sent before we listened: start at the first line boundary.
        const auto nl = bytes.find('\n');
        if (nl == std::string_view::npos) return;
        synced = true;
        bytes.remove_prefix(nl + 1);
    }
    const std::uint64_t overlong_before = splitter->overlong_dropped();
    const std::vector<std::string> lines = splitter->feed(bytes);  // "\r\n" already stripped
    for (std::uint64_t n = splitter->overlong_dropped() - overlong_before; n > 0; --n) {
        overlong.fetch_add(1);
        if (handlers.on_overlong) handlers.on_overlong();
        if (!open) return;
    }
    for (const std::string& line : lines) {
        if (handlers.on_line) handlers.on_line(line);  // the splitter skips empty lines
        if (!open) return;
    }
}

void SerialLink::Impl::write_next() {
    if (writes.empty() || !open) {
        writing = false;
        return;
    }
    writing = true;
    asio::async_write(
        port, asio::buffer(writes.front()),
        [this, a = std::weak_ptr<int>(alive), gen = generation](const error_code& ec, std::size_t) {
            // io_context thread.
            if (a.expired() || ec == asio::error::operation_aborted || !open || gen != generation) {
                return;
            }
            if (ec) return fail("write", ec);
            writes.pop_front();
            write_next();
        });
}

}  // namespace fg
