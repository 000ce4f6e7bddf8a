// core/chunk_assembly: a file reassembled from its chunks in any order, duplicates
// ignored, a changed layout starting it over, and a file that does not tile or hash
// right refused.
#include "core/chunk_assembly.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/sha256.hpp"

namespace fg {
namespace {

/// A file cut into chunks of `chunk` bytes, as the tower sends it.
struct Cut {
    std::string file;
    std::vector<std::string> payloads;

    Cut(std::string bytes, std::uint64_t chunk) : file(std::move(bytes)) {
        const auto n = chunk_count(file.size(), chunk);
        for (std::uint32_t i = 0; i < n; ++i) {
            const auto span = chunk_span(i, file.size(), chunk);
            payloads.push_back(encode_chunk(
                {"T01/NIR/1765572000999.jxl", i, n, span.offset, file.size(), sha256_hex(file)},
                std::string_view(file).substr(span.offset, span.size)));
        }
    }
};

ImageChunk parsed(const std::string& payload) {
    return std::get<ImageChunk>(parse_chunk(payload));
}

std::string file_of(std::size_t n) {
    std::string s(n, '\0');
    std::mt19937 rng(7);
    for (auto& c : s)
        c = static_cast<char>(rng());
    return s;
}

TEST(ChunkAssembly, ChunksInAnyOrderWithDuplicatesAssembleTheFileByteForByte) {
    const Cut cut(file_of(1000), 256);
    ASSERT_EQ(cut.payloads.size(), 4u);
    std::vector<std::string> order = cut.payloads;
    std::reverse(order.begin(), order.end());
    order.insert(order.begin() + 2, cut.payloads[3]);  // a resend
    ChunkAssembly a(parsed(order[0]).header);
    int duplicates = 0;
    for (const auto& p : order) {
        EXPECT_FALSE(a.complete());
        duplicates += a.take(parsed(p)) == ChunkAssembly::Took::Duplicate;
    }
    EXPECT_EQ(duplicates, 1);
    ASSERT_TRUE(a.complete());
    EXPECT_EQ(a.held_bytes(), 1000u);
    const auto f = a.assemble();
    EXPECT_EQ(f.error, "");
    EXPECT_EQ(f.bytes, cut.file);
}

TEST(ChunkAssembly, MissingListsTheIndicesNotReceivedAndAssembleRefusesUntilThen) {
    const Cut cut(file_of(1000), 256);
    ChunkAssembly a(parsed(cut.payloads[1]).header);
    a.take(parsed(cut.payloads[1]));
    a.take(parsed(cut.payloads[2]));
    EXPECT_EQ(a.missing(), (std::vector<std::uint32_t>{0, 3}));
    EXPECT_NE(a.assemble().error.find("2 of 4 chunks missing"), std::string::npos);
}

TEST(ChunkAssembly, AChunkWithAnotherLayoutStartsTheFileOver) {
    const Cut big(file_of(1000), 256);
    const Cut small(file_of(1000), 500);
    ChunkAssembly a(parsed(big.payloads[0]).header);
    a.take(parsed(big.payloads[0]));
    EXPECT_EQ(a.take(parsed(small.payloads[1])), ChunkAssembly::Took::Restarted);
    EXPECT_EQ(a.restarts(), 1u);
    EXPECT_EQ(a.missing(), (std::vector<std::uint32_t>{0}));
    a.take(parsed(small.payloads[0]));
    EXPECT_EQ(a.assemble().bytes, small.file);
}

TEST(ChunkAssembly, AFileWhoseBytesDoNotMatchItsHashIsRefused) {
    const Cut cut(file_of(300), 256);
    auto second = parsed(cut.payloads[1]);
    std::string flipped(second.data);
    flipped[0] = static_cast<char>(flipped[0] ^ 1);
    second.data = flipped;
    ChunkAssembly a(parsed(cut.payloads[0]).header);
    a.take(parsed(cut.payloads[0]));
    a.take(second);
    ASSERT_TRUE(a.complete());
    EXPECT_NE(a.assemble().error.find("differs from the header's"), std::string::npos);
}

TEST(ChunkAssembly, ChunksThatDoNotTileTheFileAreRefused) {
    const std::string file = file_of(300);
    const ChunkHeader first{"T01/NIR/1.jxl", 0, 2, 0, 300, sha256_hex(file)};
    ChunkHeader second = first;
    second.index = 1;
    second.offset = 200;  // a gap: the first chunk holds 150 bytes
    ChunkAssembly a(first);
    a.take({first, std::string_view(file).substr(0, 150)});
    a.take({second, std::string_view(file).substr(150)});
    EXPECT_NE(a.assemble().error.find("chunk 1 at offset 200, expected 150"), std::string::npos)
        << a.assemble().error;
}

TEST(ChunkAssembly, AnEmptyFileIsOneEmptyChunk) {
    const Cut cut("", 256);
    ChunkAssembly a(parsed(cut.payloads[0]).header);
    a.take(parsed(cut.payloads[0]));
    EXPECT_EQ(a.assemble().error, "");
    EXPECT_EQ(a.assemble().bytes, "");
}

}  // namespace
}  // namespace fg
