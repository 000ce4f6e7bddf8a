#pragma once
// Splits a byte stream (serial reads of any size) into lines.
//
// Accepts "\n" and "\r\n" terminators; a lone '\r' inside a line is data. A line may arrive
// across any number of feeds. Empty lines are skipped. A line longer than max_line bytes
// (terminator not counted) is discarded whole, up to its terminator, and counted; the buffer
// never holds more than max_line + 1 bytes, whatever arrives.
//
// Pure: no I/O. Not thread-safe: one owner feeds it (the control thread).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fg {

class LineSplitter {
  public:
    /// Throws std::invalid_argument when max_line is 0.
    explicit LineSplitter(std::size_t max_line = 512);

    /// The complete lines in bytes (plus what earlier feeds left), without terminators.
    std::vector<std::string> feed(std::string_view bytes);

    /// Lines discarded because they were longer than max_line.
    std::uint64_t overlong_dropped() const { return overlong_dropped_; }

    /// Bytes of the unfinished line held for the next feed (0 while discarding).
    std::size_t pending_bytes() const { return pending_.size(); }

  private:
    void append(std::string_view chunk);
    void finish_line(std::vector<std::string>& lines);
    void start_discarding();

    std::size_t max_line_;
    std::string pending_;
    bool discarding_ = false;  ///< inside an overlong line, until its '\n'
    std::uint64_t overlong_dropped_ = 0;
};

}  // namespace fg
