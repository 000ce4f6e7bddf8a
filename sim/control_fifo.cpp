#include "sim/control_fifo.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <boost/asio/buffer.hpp>
#include <cerrno>
#include <system_error>

namespace fg {
namespace {

int open_fifo(const std::string& path) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) == 0 && !S_ISFIFO(st.st_mode)) {
        throw std::system_error(EEXIST, std::generic_category(),
                                "--control " + path + ": exists and is not a FIFO");
    }
    if (::mkfifo(path.c_str(), 0600) != 0 && errno != EEXIST) {
        throw std::system_error(errno, std::generic_category(), "mkfifo " + path);
    }
    // Read-write: we are a writer ourselves, so the last outside writer closing is no EOF.
    const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw std::system_error(errno, std::generic_category(), "open " + path);
    return fd;
}

}  // namespace

ControlFifo::ControlFifo(boost::asio::io_context& io, std::string path,
                         std::function<void(const std::string& line)> on_line)
    : path_(std::move(path)), fd_(io, open_fifo(path_)), on_line_(std::move(on_line)) {}

ControlFifo::~ControlFifo() {
    stop();
    ::unlink(path_.c_str());
}

void ControlFifo::start() {
    read_next();
}

void ControlFifo::stop() {
    boost::system::error_code ignored;
    fd_.cancel(ignored);
}

void ControlFifo::read_next() {
    fd_.async_read_some(
        boost::asio::buffer(buf_), [this, alive = std::weak_ptr<int>(alive_)](
                                       const boost::system::error_code& ec, std::size_t n) {
            // io_context thread.
            if (alive.expired() || ec) return;
            for (const std::string& line : splitter_.feed(std::string_view(buf_.data(), n)))
                on_line_(line);
            read_next();
        });
}

}  // namespace fg
