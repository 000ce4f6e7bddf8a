#include "fastjxl/codestream_header.hpp"

namespace fg::fastjxl {
namespace {

// SizeHeader dimension: U32(1 + u(9), 1 + u(13), 1 + u(18), 1 + u(30)).
void write_dimension(BitWriter& out, std::uint32_t size) {
    const std::uint32_t v = size - 1;
    if (v < (1U << 9)) {
        out.write(2, 0);
        out.write(9, v);
    } else if (v < (1U << 13)) {
        out.write(2, 1);
        out.write(13, v);
    } else if (v < (1U << 18)) {
        out.write(2, 2);
        out.write(18, v);
    } else {
        out.write(2, 3);
        out.write(30, v);
    }
}

void write_colour_encoding(BitWriter& out, unsigned channels) {
    if (channels == 3) {
        out.write(1, 1);  // all_default: sRGB primaries, D65, sRGB transfer, relative intent
        return;
    }
    out.write(1, 0);   // not all_default
    out.write(1, 0);   // no ICC profile
    out.write(2, 1);   // colour space kGrey
    out.write(2, 1);   // white point kD65
    out.write(1, 0);   // no gamma: an enumerated transfer function follows
    out.write(2, 2);   // transfer function U32 selector 2: 2 + u(4)
    out.write(4, 11);  // kSRGB (13)
    out.write(2, 1);   // rendering intent kRelative
}

}  // namespace

void write_image_header(BitWriter& out, std::uint32_t width, std::uint32_t height,
                        unsigned channels, unsigned orientation) {
    out.write(8, 0xFF);  // signature FF 0A
    out.write(8, 0x0A);
    out.write(1, 0);  // SizeHeader: not div8
    write_dimension(out, height);
    out.write(3, 0);  // no aspect ratio shortcut: width follows
    write_dimension(out, width);

    const bool extra_fields = orientation != 1;
    out.write(1, 0);  // ImageMetadata not all_default
    out.write(1, extra_fields ? 1 : 0);
    if (extra_fields) {
        out.write(3, orientation - 1);
        out.write(1, 0);  // no intrinsic size
        out.write(1, 0);  // no preview
        out.write(1, 0);  // no animation
    }
    out.write(1, 0);  // integer samples
    out.write(2, 0);  // bits_per_sample U32 selector 0: 8
    out.write(1, 1);  // modular_16_bit_buffer_sufficient
    out.write(2, 0);  // no extra channels
    out.write(1, 0);  // not XYB: the samples are the pixels
    write_colour_encoding(out, channels);
    if (extra_fields) out.write(1, 1);  // tone mapping all_default
    out.write(2, 0);                    // no extensions
    out.write(1, 1);                    // default custom transform data
    out.pad_to_byte();
}

void write_frame_header(BitWriter& out) {
    out.write(1, 0);  // not all_default
    out.write(2, 0);  // regular frame
    out.write(1, 1);  // modular encoding
    out.write(2, 0);  // no flags
    out.write(1, 0);  // no YCbCr
    out.write(2, 0);  // upsampling 1
    out.write(2, 1);  // group_size_shift 1: 256x256 groups
    out.write(2, 0);  // one pass
    out.write(1, 0);  // no crop
    out.write(2, 0);  // blend mode kReplace
    out.write(1, 1);  // is_last
    out.write(2, 0);  // no name
    out.write(1, 0);  // loop filter not all_default ...
    out.write(1, 0);  // ... no Gaborish
    out.write(2, 0);  // ... no EPF
    out.write(2, 0);  // ... no loop filter extensions
    out.write(2, 0);  // no frame header extensions
}

void write_toc(BitWriter& out, const std::vector<std::uint32_t>& section_bytes) {
    out.write(1, 0);  // not permuted
    out.pad_to_byte();
    for (std::uint32_t sz : section_bytes) {
        if (sz < 1024) {
            out.write(2, 0);
            out.write(10, sz);
        } else if (sz - 1024 < (1U << 14)) {
            out.write(2, 1);
            out.write(14, sz - 1024);
        } else if (sz - 17408 < (1U << 22)) {
            out.write(2, 2);
            out.write(22, sz - 17408);
        } else {
            out.write(2, 3);
            out.write(30, sz - 4211712);
        }
    }
    out.pad_to_byte();
}

}  // namespace fg::fastjxl
