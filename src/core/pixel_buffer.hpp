#pragma once
// The bytes of one frame, owned by exactly one Frame at a time: move-only, so a
// frame's pixels are never copied by accident on their way from the camera to the
// encoder (a copy does not compile). A buffer may have a home (a camera's
// PixelPool): when the frame is done with (saved, failed or dropped), the
// destructor hands the bytes back there, so the next frame reuses the memory
// instead of allocating and zero-filling megabytes again.
//
// Threads: a buffer belongs to one thread at a time (it moves with its frame); its
// home must be thread-safe, as a buffer is usually released on an encoder thread.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace fg {

/// Where a buffer's bytes go when the buffer is released. Thread-safe.
class PixelHome {
  public:
    virtual ~PixelHome() = default;
    virtual void give_back(std::vector<std::uint8_t> bytes) noexcept = 0;
};

class PixelBuffer {
  public:
    PixelBuffer() = default;
    /// Bytes with no home: freed on release (tests, tools, one-off frames).
    PixelBuffer(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {}  // NOLINT
    PixelBuffer(std::vector<std::uint8_t> bytes, std::shared_ptr<PixelHome> home)
        : bytes_(std::move(bytes)), home_(std::move(home)) {}
    ~PixelBuffer() { release(); }
    PixelBuffer(PixelBuffer&& other) noexcept = default;
    PixelBuffer& operator=(PixelBuffer&& other) noexcept;
    PixelBuffer(const PixelBuffer&) = delete;
    PixelBuffer& operator=(const PixelBuffer&) = delete;
    /// Replaces the bytes (the old ones go home first); the new ones have no home.
    PixelBuffer& operator=(std::vector<std::uint8_t> bytes);

    const std::uint8_t* data() const { return bytes_.data(); }
    std::uint8_t* data() { return bytes_.data(); }
    std::size_t size() const { return bytes_.size(); }
    bool empty() const { return bytes_.empty(); }
    std::uint8_t& operator[](std::size_t i) { return bytes_[i]; }
    std::uint8_t operator[](std::size_t i) const { return bytes_[i]; }
    void resize(std::size_t n) { bytes_.resize(n); }
    void assign(std::size_t n, std::uint8_t value) { bytes_.assign(n, value); }
    void clear() { bytes_.clear(); }
    /// The vector itself, for code that fills one (a renderer, a debayer).
    std::vector<std::uint8_t>& bytes() { return bytes_; }
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }
    bool has_home() const { return home_ != nullptr; }

    /// Hands the bytes to the home (or frees them); the buffer is empty afterwards.
    void release() noexcept;

  private:
    std::vector<std::uint8_t> bytes_;
    std::shared_ptr<PixelHome> home_;  // shared: a frame may outlive its camera
};

}  // namespace fg
