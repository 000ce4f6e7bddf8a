#include "fastjxl/bit_writer.hpp"

#include <algorithm>

namespace fg::fastjxl {

void BitWriter::grow(std::size_t need) {
    // Uninitialised storage: a 5 MP frame's worst case is never touched, only what is written.
    const std::size_t cap = std::max(need, capacity_ * 2);
    std::unique_ptr<std::uint8_t[]> bigger(new std::uint8_t[cap]);
    if (size_ > 0) std::memcpy(bigger.get(), data_.get(), size_);
    data_ = std::move(bigger);
    capacity_ = cap;
}

void BitWriter::append_bytes(const std::uint8_t* bytes, std::size_t n) {
    reserve(n);
    if (n > 0) std::memcpy(data_.get() + size_, bytes, n);
    size_ += n;
}

}  // namespace fg::fastjxl
