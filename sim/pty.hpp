#pragma once
// A pseudo-terminal pair for the simulated motor controller.
//
// The simulator is the master side; clients (firegimbal's SerialLink, `cat`) open the
// slave path like a serial port. The simulator keeps its own slave descriptor open in raw
// mode (cfmakeraw: no echo, no line discipline), so master reads never fail with EIO while
// no client is attached, and a client opening and closing the slave does not hang it up.
// The master is non-blocking: bytes nobody reads pile up in the slave's input queue until
// it is full, then write_or_drop() drops them, as a real UART loses bytes nobody reads.
//
// With a link path, a symlink to the slave is kept there: created as a temp name and
// renamed over the path (atomic replace of a stale link), removed on destruction if it
// still points to this pty.
//
// Not thread-safe: one owner. Construction throws std::system_error naming the step.

#include <cstddef>
#include <string>
#include <string_view>

#include "io/unique_fd.hpp"

namespace fg {

class Pty {
  public:
    /// Opens the pair; with a non-empty link_path, also places the symlink there.
    explicit Pty(std::string link_path = {});
    ~Pty();
    Pty(const Pty&) = delete;
    Pty& operator=(const Pty&) = delete;

    /// Non-blocking master descriptor (still owned by this object).
    int master_fd() const { return master_.get(); }
    /// /dev/pts/N
    const std::string& slave_path() const { return slave_path_; }
    /// The symlink, or empty.
    const std::string& link_path() const { return link_path_; }
    /// What a client opens: the symlink if set, else the slave path.
    const std::string& device_path() const { return link_path_.empty() ? slave_path_ : link_path_; }

    /// Writes what the master takes without blocking; returns the bytes written
    /// (the rest is dropped: no client is reading, or its queue is full).
    std::size_t write_or_drop(std::string_view bytes);

  private:
    void place_link();
    void remove_link() noexcept;

    UniqueFd master_;
    UniqueFd slave_;
    std::string slave_path_;
    std::string link_path_;
};

}  // namespace fg
