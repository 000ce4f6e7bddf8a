#pragma once
// LSB-first bit writer for JPEG XL codestreams (ISO/IEC 18181-1 reads bits LSB first).
//
// The hot path (put) does no bounds check: callers reserve() room for the worst case of
// a row before writing it, which keeps the per-pixel cost to a shift, an or and a store.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

namespace fg::fastjxl {

class BitWriter {
  public:
    /// Makes room for `more_bytes` further bytes (plus slack for the 4-byte stores).
    void reserve(std::size_t more_bytes) {
        const std::size_t need = size_ + more_bytes + 16;
        if (need > capacity_) grow(need);
    }

    /// Appends the low `nbits` (<= 32) bits of `bits`; bits above nbits must be zero.
    void put(unsigned nbits, std::uint64_t bits) {
        acc_ |= bits << nacc_;
        nacc_ += nbits;
        if (nacc_ >= 32) {
            const auto low = static_cast<std::uint32_t>(acc_);
            std::memcpy(data_.get() + size_, &low, 4);  // little-endian host (x86, arm64)
            size_ += 4;
            acc_ >>= 32;
            nacc_ -= 32;
        }
    }

    /// put() with its own bounds check, for headers and other cold paths.
    void write(unsigned nbits, std::uint64_t bits) {
        reserve(8);
        put(nbits, bits);
    }

    /// Pads with zero bits to the next byte boundary (sections and the TOC are byte-aligned).
    void pad_to_byte() {
        if (nacc_ % 8 != 0) put(8 - nacc_ % 8, 0);
        flush_whole_bytes();
    }

    /// Appends raw bytes; the writer must be byte-aligned (after pad_to_byte()).
    void append_bytes(const std::uint8_t* bytes, std::size_t n);

    std::size_t bits_written() const { return size_ * 8 + nacc_; }
    /// Bytes so far; valid after pad_to_byte().
    std::size_t byte_size() const { return size_; }
    const std::uint8_t* data() const { return data_.get(); }
    void clear() {
        size_ = 0;
        acc_ = 0;
        nacc_ = 0;
    }

  private:
    void flush_whole_bytes() {
        while (nacc_ >= 8) {
            data_[size_++] = static_cast<std::uint8_t>(acc_);
            acc_ >>= 8;
            nacc_ -= 8;
        }
    }
    void grow(std::size_t need);

    std::unique_ptr<std::uint8_t[]> data_;
    std::size_t capacity_ = 0;
    std::size_t size_ = 0;
    std::uint64_t acc_ = 0;
    unsigned nacc_ = 0;
};

}  // namespace fg::fastjxl
