#include "core/pixel_buffer.hpp"

#include <utility>

namespace fg {

PixelBuffer& PixelBuffer::operator=(PixelBuffer&& other) noexcept {
    if (this != &other) {
        release();
        bytes_ = std::move(other.bytes_);
        home_ = std::move(other.home_);
        other.bytes_.clear();
    }
    return *this;
}

PixelBuffer& PixelBuffer::operator=(std::vector<std::uint8_t> bytes) {
    release();
    bytes_ = std::move(bytes);
    return *this;
}

void PixelBuffer::release() noexcept {
    if (home_ && bytes_.capacity() > 0) home_->give_back(std::move(bytes_));
    bytes_ = {};
    home_.reset();
}

}  // namespace fg
