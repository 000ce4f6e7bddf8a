#pragma once
// LSB-first bit writer for JPEG XL codestreams (ISO/IEC 18181-1 reads bits LSB first).
//
// The hot path (put) does no bounds check: callers reserve() room for the worst case of
// a row before writing it, which keeps the per-pixel cost to shifts, an or and a store.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>

namespace fg::fastjxl {

/// A writer's position and pending bits as plain values, for hot loops: kept in locals they
/// stay in registers, whereas a BitWriter's members are reloaded and stored on every put
/// (its byte stores may alias them). BitWriter::cursor() hands one out, commit() takes it back.
struct BitCursor {
    std::uint8_t* out = nullptr;
    std::uint64_t acc = 0;
    unsigned nacc = 0;  ///< pending bits in acc, fewer than 8 between puts

    /// Appends the low `nbits` (<= 56) bits of `bits`; bits above nbits must be zero.
    /// Branchless: always stores 8 bytes and keeps at most 7 bits pending.
    void put(unsigned nbits, std::uint64_t bits) {
        acc |= bits << nacc;
        nacc += nbits;
        std::memcpy(out, &acc, 8);  // little-endian host (x86, arm64)
        out += nacc >> 3;
        acc >>= nacc & ~7U;
        nacc &= 7U;
    }
};

class BitWriter {
  public:
    /// Makes room for `more_bytes` further bytes (plus slack for the 8-byte stores).
    void reserve(std::size_t more_bytes) {
        const std::size_t need = size_ + more_bytes + 16;
        if (need > capacity_) grow(need);
    }

    /// Appends the low `nbits` (<= 56) bits of `bits`; bits above nbits must be zero.
    void put(unsigned nbits, std::uint64_t bits) {
        BitCursor c = cursor();
        c.put(nbits, bits);
        commit(c);
    }

    /// The current position for a hot loop (after reserve()); no other call until commit().
    BitCursor cursor() { return {data_.get() + size_, acc_, nacc_}; }
    void commit(const BitCursor& c) {
        size_ = static_cast<std::size_t>(c.out - data_.get());
        acc_ = c.acc;
        nacc_ = c.nacc;
    }

    /// put() with its own bounds check, for headers and other cold paths.
    void write(unsigned nbits, std::uint64_t bits) {
        reserve(8);
        put(nbits, bits);
    }

    /// Pads with zero bits to the next byte boundary (sections and the TOC are byte-aligned).
    void pad_to_byte() {
        if (nacc_ != 0) put(8 - nacc_, 0);  // put() leaves fewer than 8 bits pending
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
    void grow(std::size_t need);

    std::unique_ptr<std::uint8_t[]> data_;
    std::size_t capacity_ = 0;
    std::size_t size_ = 0;
    std::uint64_t acc_ = 0;
    unsigned nacc_ = 0;
};

}  // namespace fg::fastjxl
