// Packing a camera buffer's image part into tight rows (issue 9 item 7: a camera whose
// PayloadSize is larger than the image, or whose rows are padded, made every frame fail).
#include "core/image_rows.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace fg {
namespace {

// A synthetic camera buffer: `offset` leader bytes (0xEE), then `height` rows of
// width*bpp pixel bytes each followed by `padding` bytes (0xAA), then `tail` bytes
// (0xCC: PayloadSize rounding or chunk data). Pixel byte i of row y is y * 16 + i.
std::vector<std::uint8_t> padded_buffer(const ImageRows& r, std::size_t offset, std::size_t tail) {
    std::vector<std::uint8_t> b(offset, 0xEE);
    for (std::uint32_t y = 0; y < r.height; ++y) {
        for (std::size_t i = 0; i < r.row_bytes(); ++i)
            b.push_back(static_cast<std::uint8_t>(y * 16 + i));
        b.insert(b.end(), r.row_padding, 0xAA);
    }
    b.insert(b.end(), tail, 0xCC);
    return b;
}

std::vector<std::uint8_t> packed(const ImageRows& r) {
    std::vector<std::uint8_t> b;
    for (std::uint32_t y = 0; y < r.height; ++y)
        for (std::size_t i = 0; i < r.row_bytes(); ++i)
            b.push_back(static_cast<std::uint8_t>(y * 16 + i));
    return b;
}

TEST(ImageRows, APayloadLargerThanTheImageYieldsExactlyTheImageBytes) {
    const ImageRows r{4, 3, 1, 0};
    auto buf = padded_buffer(r, 0, 100);  // PayloadSize rounded up by 100 bytes
    ASSERT_FALSE(pack_image_rows(buf, 0, r));
    buf.resize(r.packed_bytes());
    EXPECT_EQ(buf, packed(r));
    EXPECT_EQ(buf.size(), 4u * 3u);  // what the encoder requires: width x height x channels
}

TEST(ImageRows, PaddedRowsAreCompactedAndTheRowStrideHonoured) {
    const ImageRows r{3, 4, 3, 7};  // RGB8, 9 bytes a row, 7 bytes of padding after each
    auto buf = padded_buffer(r, 0, 16);
    ASSERT_FALSE(pack_image_rows(buf, 0, r));
    EXPECT_EQ(std::vector<std::uint8_t>(buf.begin(), buf.begin() + r.packed_bytes()), packed(r));
}

TEST(ImageRows, AnImagePartAfterALeaderMovesToTheFront) {
    const ImageRows r{5, 2, 1, 3};
    auto buf = padded_buffer(r, 11, 5);
    ASSERT_FALSE(pack_image_rows(buf, 11, r));
    EXPECT_EQ(std::vector<std::uint8_t>(buf.begin(), buf.begin() + r.packed_bytes()), packed(r));
}

TEST(ImageRows, TheLastRowsPaddingMayBeMissing) {
    const ImageRows r{4, 3, 1, 4};
    auto buf = padded_buffer(r, 0, 0);
    buf.resize(buf.size() - r.row_padding);
    EXPECT_EQ(image_span_bytes(r), buf.size());
    ASSERT_FALSE(pack_image_rows(buf, 0, r));
    EXPECT_EQ(std::vector<std::uint8_t>(buf.begin(), buf.begin() + r.packed_bytes()), packed(r));
}

TEST(ImageRows, AShortBufferIsRefusedNamingTheSizesAndLeftUnchanged) {
    const ImageRows r{4, 3, 1, 2};
    auto buf = padded_buffer(r, 2, 0);
    buf.pop_back();
    buf.pop_back();
    buf.pop_back();  // the last row's padding and one of its pixel bytes missing
    const auto before = buf;
    const auto problem = pack_image_rows(buf, 2, r);
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->find("needs 16 bytes from offset 2"), std::string::npos) << *problem;
    EXPECT_NE(problem->find("the buffer has 17"), std::string::npos) << *problem;
    EXPECT_EQ(buf, before);
    EXPECT_TRUE(pack_image_rows(buf, 100, r));  // an offset beyond the buffer
}

}  // namespace
}  // namespace fg
