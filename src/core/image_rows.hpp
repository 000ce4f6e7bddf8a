#pragma once
// Packing a camera buffer's image into the tight rows the encoder needs
// (Frame::pixels: width x height x bytes_per_pixel, rows top to bottom, no gaps).
//
// GenICam buffers may be larger than the image: a PayloadSize rounded up, chunk data
// after the image, a leader before it (the image part starts at an offset), and rows
// padded to a stride (GenICam's x padding: bytes after each row). Pure: no I/O.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace fg {

struct ImageRows {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::size_t bytes_per_pixel = 1;
    std::size_t row_padding = 0;  ///< bytes after each row (the stride is row + padding)

    std::size_t row_bytes() const { return std::size_t{width} * bytes_per_pixel; }
    std::size_t packed_bytes() const { return row_bytes() * height; }
};

/// The bytes an image of `rows` needs in a buffer: every row and the padding between
/// rows (the last row's padding may be missing).
std::size_t image_span_bytes(const ImageRows& rows);

/// Moves the image that starts `offset` bytes into `buffer` to the buffer's front as
/// packed rows (packed_bytes() long), in place, without allocating. Returns the problem
/// (naming the sizes) and leaves `buffer` unchanged when the image does not fit in it.
std::optional<std::string> pack_image_rows(std::span<std::uint8_t> buffer, std::size_t offset,
                                           const ImageRows& rows);

}  // namespace fg
