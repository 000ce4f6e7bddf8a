// The image lane's chunk records (core/chunk_record.hpp): a round trip, the layout of a
// file's records, and every damaged or foreign record refused rather than resent.

#include "core/chunk_record.hpp"

#include <gtest/gtest.h>

#include "core/sha256.hpp"

namespace fg {
namespace {

const std::string kHash = sha256_hex("x");

TEST(ChunkRecord, ARecordSurvivesItsJournalText) {
    const ChunkRecord r{"RGB/1765572000123.jxl", 2, 7, 262144, 1812345, kHash};
    const auto back = parse_chunk_record(encode_chunk_record(r));
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, r);
}

TEST(ChunkRecord, AFilesRecordsCoverEveryChunkOnceInOrder) {
    const auto all = chunk_records("NIR/5.jxl", 2500, 1000, kHash);
    ASSERT_EQ(all.size(), 3u);
    for (std::uint32_t i = 0; i < 3; ++i) {
        EXPECT_EQ(all[i].index, i);
        EXPECT_EQ(all[i].count, 3u);
    }
    const ChunkHeader last = chunk_header(all[2], "T01");
    EXPECT_EQ(last.id, "T01/NIR/5.jxl");
    EXPECT_EQ(last.offset, 2000u);
    EXPECT_EQ(last.bytes, 2500u);
}

TEST(ChunkRecord, AnEmptyFileIsOneEmptyChunk) {
    const auto all = chunk_records("NIR/5.jxl", 0, 1000, kHash);
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].count, 1u);
}

TEST(ChunkRecord, SelectedIndicesAreSortedDeduplicatedAndThoseBeyondTheFileLeftOut) {
    const auto some = chunk_records("NIR/5.jxl", 2500, 1000, kHash, {2, 0, 2, 3, 99});
    ASSERT_EQ(some.size(), 2u);
    EXPECT_EQ(some[0].index, 0u);
    EXPECT_EQ(some[1].index, 2u);
}

TEST(ChunkRecord, DamagedOrForeignRecordsAreRefused) {
    EXPECT_FALSE(parse_chunk_record(""));
    EXPECT_FALSE(parse_chunk_record("{\"id\":\"T01/RGB/1.jxl\",\"seq\":3}"));  // a CamEvent
    const ChunkRecord good{"RGB/1.jxl", 0, 3, 1000, 2500, kHash};
    auto with = [&](auto change) {
        ChunkRecord r = good;
        change(r);
        return parse_chunk_record(encode_chunk_record(r));
    };
    EXPECT_TRUE(with([](ChunkRecord&) {}));
    EXPECT_FALSE(with([](ChunkRecord& r) { r.file = "../etc/passwd"; }));
    EXPECT_FALSE(with([](ChunkRecord& r) { r.file = "/RGB/1.jxl"; }));
    EXPECT_FALSE(with([](ChunkRecord& r) { r.index = 3; }));
    EXPECT_FALSE(with([](ChunkRecord& r) { r.count = 4; })) << "count does not fit bytes";
    EXPECT_FALSE(with([](ChunkRecord& r) { r.chunk_bytes = 0; }));
    EXPECT_FALSE(with([](ChunkRecord& r) { r.sha256 = "ABC"; }));
}

}  // namespace
}  // namespace fg
