#pragma once
// firegimbal-sim --control PATH: a named pipe whose lines are handed to a callback
// (fault injection, sim/sim_faults.hpp). Created at PATH (an existing FIFO is reused),
// removed on destruction. It is opened read-write, so writers may come and go
// (`echo 'stall on' > PATH`) without an end-of-file.
//
// Threads: the callback runs on the io_context's thread.

#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <functional>
#include <memory>
#include <string>

#include "core/line_splitter.hpp"

namespace fg {

class ControlFifo {
  public:
    /// Throws std::system_error when PATH cannot be made a FIFO or opened.
    ControlFifo(boost::asio::io_context& io, std::string path,
                std::function<void(const std::string& line)> on_line);
    ~ControlFifo();
    ControlFifo(const ControlFifo&) = delete;
    ControlFifo& operator=(const ControlFifo&) = delete;

    void start();
    void stop();

  private:
    void read_next();

    std::string path_;
    boost::asio::posix::stream_descriptor fd_;
    std::function<void(const std::string&)> on_line_;
    LineSplitter splitter_;
    std::array<char, 512> buf_{};
    std::shared_ptr<int> alive_ = std::make_shared<int>(0);
};

}  // namespace fg
