#pragma once
// A camera's spare frame buffers. take() hands out a buffer of the asked size,
// reusing a returned one when it is big enough, so a steady stream of frames stops
// allocating (and the kernel or the vector stops zero-filling) megabytes per
// frame. At most `max_idle` returned buffers are kept; more are freed, so a burst
// of queued frames does not stay resident after it drained.
//
// Create it with std::make_shared: the buffers it hands out keep it alive.
// Threads: every member is thread-safe (cameras take, encoders give back).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "core/pixel_buffer.hpp"

namespace fg {

class PixelPool final : public PixelHome, public std::enable_shared_from_this<PixelPool> {
  public:
    struct Stats {
        std::uint64_t allocated = 0;  ///< take() found no spare big enough: new memory
        std::uint64_t reused = 0;     ///< take() handed a returned buffer out again
        std::uint64_t freed = 0;      ///< returned while max_idle were already spare
        std::size_t idle = 0;         ///< spare buffers now
    };

    explicit PixelPool(std::size_t max_idle);

    /// `bytes` long; its contents are whatever the last frame left (callers overwrite
    /// every byte). Released, it comes back here.
    PixelBuffer take(std::size_t bytes);
    /// The same, as a bare vector that the caller wraps later (a stream buffer
    /// that becomes a frame only when it is kept).
    std::vector<std::uint8_t> take_bytes(std::size_t bytes);
    /// Wraps bytes taken from here, so releasing the buffer returns them.
    PixelBuffer adopt(std::vector<std::uint8_t> bytes);
    void give_back(std::vector<std::uint8_t> bytes) noexcept override;

    Stats stats() const;

  private:
    const std::size_t max_idle_;
    mutable std::mutex mu_;
    std::vector<std::vector<std::uint8_t>> idle_;
    Stats stats_;
};

}  // namespace fg
