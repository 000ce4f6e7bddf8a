#pragma once
// What a child process writes to a pipe or a pty's master, read as it arrives, for
// tests that talk to the daemon's console. Waits poll the descriptor (no sleeping).
//
// Threads: one test thread.

#include <chrono>
#include <string>

namespace fg::test {

class OutputReader {
  public:
    explicit OutputReader(int fd) : fd_(fd) {}

    /// Waits until the output holds `text` after what earlier waits consumed; true
    /// when it did within `timeout`, false on timeout or when the writer is gone.
    bool wait_for(const std::string& text, std::chrono::milliseconds timeout);
    /// Everything read so far ('\r' of a terminal's "\r\n" dropped).
    const std::string& seen() const { return seen_; }

  private:
    int fd_;
    std::string seen_;
    std::size_t consumed_ = 0;
};

/// Writes `line` and a newline to `fd`, as an operator typing it; false when the
/// write fell short.
bool type_line(int fd, const std::string& line);

}  // namespace fg::test
