#pragma once
// The operator console: commands typed on stdin (core/console_grammar), answers on
// stdout (logs stay on stderr). Operator commands go through the hooks to
// Daemon::execute, so they behave exactly as the same command over MQTT.
//
// Runs only when stdin is a terminal or a pipe. A regular file, /dev/null (what
// systemd gives a service) or a closed stdin leaves it off and the daemon runs on;
// a closed fd 0 or 1 is reserved with /dev/null so no later open() reuses it.
// End of input (Ctrl-D, the pipe's writer gone) turns the console off, nothing else.
//
// Never blocks the control loop: stdin is waited on through Asio (async_wait, then
// one read() of what is there); answers are queued (bounded) and written in small
// pieces when stdout is writable (a regular-file stdout is written directly).
// Descriptors are never switched to O_NONBLOCK: on a terminal fds 0-2 share one file
// description, and logging to stderr must keep its blocking writes.
//
// Threading: every method and every completion handler runs on the control thread
// (the io_context's one thread); the hooks are called there too.

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <cstdint>
#include <functional>
#include <string>

#include "core/line_splitter.hpp"
#include "core/messages.hpp"
#include "core/operator_command.hpp"

namespace fg {

/// What fds 0 and 1 are. Looked at once, before anything else opens a file: a closed
/// fd 0 or 1 is then reserved with /dev/null, so no pty, socket or pipe opened later
/// takes its number and gets read as commands or written with answers.
struct ConsoleStdio {
    enum class Output { Async, Direct, None };
    bool input_usable = false;  ///< stdin is a terminal or a pipe
    bool input_is_tty = false;
    std::string input_kind;        ///< "terminal", "pipe", or why stdin cannot be used
    Output output = Output::None;  ///< Direct: a regular file; None: closed
};

class Console {
  public:
    struct Hooks {
        std::function<CommandResult(const OperatorCommand&)> execute;  ///< Daemon::execute
        std::function<StatusReport()> status;                          ///< Daemon::status
        std::function<void()> quit;                                    ///< shut down as on SIGTERM
    };

    /// Call first thing (see ConsoleStdio).
    static ConsoleStdio probe_stdio();

    Console(boost::asio::io_context& io, const ConsoleStdio& stdio, Hooks hooks);
    ~Console();
    Console(const Console&) = delete;
    Console& operator=(const Console&) = delete;

    /// Starts reading stdin when it is a terminal or a pipe; returns whether it did
    /// (the log says why not).
    bool start();
    /// Stops reading; what is queued for stdout gets one last non-blocking write.
    void stop();

    bool reading() const { return reading_; }

  private:
    using Output = ConsoleStdio::Output;

    void wait_readable();
    void on_readable();
    void handle_line(const std::string& line);
    void say(std::string text);
    void flush();
    void on_writable();
    void write_some(std::size_t max_bytes);

    Hooks hooks_;
    ConsoleStdio stdio_;
    boost::asio::posix::stream_descriptor in_;
    boost::asio::posix::stream_descriptor out_;
    int out_fd_ = -1;  ///< the descriptor answers go to (a dup of 1, or 1 when direct)
    Output output_ = Output::None;
    LineSplitter splitter_;
    std::string pending_out_;
    bool writing_ = false;
    bool reading_ = false;
    std::uint64_t out_dropped_ = 0;
};

}  // namespace fg
