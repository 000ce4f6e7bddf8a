#include "core/image_rows.hpp"

#include <cstring>

namespace fg {

std::size_t image_span_bytes(const ImageRows& r) {
    if (r.height == 0) return 0;
    return (r.row_bytes() + r.row_padding) * (r.height - 1) + r.row_bytes();
}

std::optional<std::string> pack_image_rows(std::span<std::uint8_t> buffer, std::size_t offset,
                                           const ImageRows& r) {
    const std::size_t need = image_span_bytes(r);
    if (offset > buffer.size() || buffer.size() - offset < need) {
        return "image " + std::to_string(r.width) + "x" + std::to_string(r.height) + " at " +
               std::to_string(r.bytes_per_pixel) + " byte(s) per pixel, " +
               std::to_string(r.row_padding) + " padding byte(s) per row, needs " +
               std::to_string(need) + " bytes from offset " + std::to_string(offset) +
               "; the buffer has " + std::to_string(buffer.size());
    }
    const std::size_t row = r.row_bytes();
    const std::size_t stride = row + r.row_padding;
    if (offset == 0 && r.row_padding == 0) return std::nullopt;  // already packed
    // Row y moves from offset + y * stride to y * row: never forward, so rows copied
    // in order never overwrite one still to be copied (memmove handles the overlap).
    for (std::uint32_t y = 0; y < r.height; ++y) {
        std::memmove(buffer.data() + std::size_t{y} * row, buffer.data() + offset + y * stride,
                     row);
    }
    return std::nullopt;
}

}  // namespace fg
