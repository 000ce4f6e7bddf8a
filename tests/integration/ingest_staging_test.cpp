// tools/ingest/staging_area and assembler on a real filesystem: the steps several
// workers race on (docs/ingest.md "The staging area").
#include <gtest/gtest.h>

#include "assembler.hpp"
#include "core/sha256.hpp"
#include "staging_area.hpp"
#include "tests/support/process.hpp"

namespace fg::ingest {
namespace {

namespace fs = std::filesystem;

const ImageId kId{"T01", "RGB", 1765572000123};

struct Cut {
    std::string data;
    std::vector<std::string> payloads;
};

Cut cut(const std::string& data, std::uint64_t chunk_bytes) {
    Cut c{data, {}};
    ChunkHeader h{kId.text(), 0,           chunk_count(data.size(), chunk_bytes),
                  0,          data.size(), sha256_hex(data)};
    for (std::uint32_t i = 0; i < h.count; ++i) {
        const auto span = chunk_span(i, data.size(), chunk_bytes);
        h.index = i;
        h.offset = span.offset;
        c.payloads.push_back(
            encode_chunk(h, std::string_view(data).substr(span.offset, span.size)));
    }
    return c;
}

ImageChunk chunk(const std::string& payload) {
    return std::get<ImageChunk>(parse_chunk(payload));
}

class IngestStaging : public ::testing::Test {
  protected:
    test::TempDir dir_{"fg-ingest-staging"};
    StagingArea area_{dir_.path()};
};

TEST_F(IngestStaging, ASecondCopyOfAChunkIsADuplicateAndTheLastOneCompletes) {
    const Cut c = cut(std::string(1000, 'x'), 400);
    EXPECT_EQ(area_.stage_chunk(kId, chunk(c.payloads[0])).what, StagingArea::Staged::Added);
    EXPECT_EQ(area_.stage_chunk(kId, chunk(c.payloads[0])).what, StagingArea::Staged::Duplicate);
    EXPECT_FALSE(area_.stage_chunk(kId, chunk(c.payloads[2])).complete);
    EXPECT_TRUE(area_.stage_chunk(kId, chunk(c.payloads[1])).complete);
    const StagedFile f = area_.inspect(area_.staging_dir(kId), kId);
    EXPECT_EQ(f.count, 3u);
    EXPECT_EQ(f.present, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST_F(IngestStaging, OnlyOneOfTwoClaimsWinsAndTheFileIsArchivedOnce) {
    const Cut c = cut(std::string(1000, 'y'), 400);
    for (const auto& p : c.payloads)
        area_.stage_chunk(kId, chunk(p));
    const auto first = area_.claim(kId, 1);
    const auto second = area_.claim(kId, 2);
    ASSERT_TRUE(first);
    EXPECT_FALSE(second);
    const Assembled a = assemble_claim(*first, kId, area_.final_path(kId));
    EXPECT_EQ(a.outcome, Assembled::Outcome::Archived) << a.error;
    EXPECT_EQ(test::read_file(area_.final_path(kId)), c.data);
    // The same chunks again (a resend): the archive already has it.
    for (const auto& p : c.payloads)
        EXPECT_EQ(area_.stage_chunk(kId, chunk(p)).what, StagingArea::Staged::Archived);
}

TEST_F(IngestStaging, AClaimPutBackMergesWithChunksStagedSince) {
    const Cut c = cut(std::string(1000, 'z'), 400);
    area_.stage_chunk(kId, chunk(c.payloads[0]));
    area_.stage_chunk(kId, chunk(c.payloads[1]));
    const auto claim = area_.claim(kId, 5);
    ASSERT_TRUE(claim);
    area_.stage_chunk(kId, chunk(c.payloads[2]));  // into a fresh folder
    EXPECT_EQ(area_.release(*claim, kId), "");
    EXPECT_FALSE(fs::exists(*claim));
    EXPECT_EQ(area_.inspect(area_.staging_dir(kId), kId).present,
              (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST_F(IngestStaging, AChunkWithAnotherLayoutStartsTheFileOver) {
    const Cut old_cut = cut(std::string(1000, 'a'), 400);
    const Cut new_cut = cut(std::string(1000, 'a'), 500);
    area_.stage_chunk(kId, chunk(old_cut.payloads[0]));
    area_.stage_chunk(kId, chunk(old_cut.payloads[2]));
    const auto r = area_.stage_chunk(kId, chunk(new_cut.payloads[1]));
    EXPECT_TRUE(r.restarted);
    const StagedFile f = area_.inspect(area_.staging_dir(kId), kId);
    EXPECT_EQ(f.count, 2u);
    EXPECT_EQ(f.present, (std::vector<std::uint32_t>{1}));
}

TEST_F(IngestStaging, ABadHashIsABadFileAndNothingIsArchived) {
    Cut c = cut(std::string(1000, 'b'), 400);
    c.payloads[1].back() ^= 1;
    for (const auto& p : c.payloads)
        area_.stage_chunk(kId, chunk(p));
    const auto claim = area_.claim(kId, 1);
    ASSERT_TRUE(claim);
    const Assembled a = assemble_claim(*claim, kId, area_.final_path(kId));
    EXPECT_EQ(a.outcome, Assembled::Outcome::BadFile);
    EXPECT_NE(a.error.find("SHA-256"), std::string::npos) << a.error;
    EXPECT_FALSE(fs::exists(area_.final_path(kId)));
}

TEST_F(IngestStaging, OnlyOneWorkerTakesAFetchAttempt) {
    ASSERT_EQ(area_.mark_expected(kId, 1000), "");
    EXPECT_TRUE(area_.take_fetch(kId, 1, 2000));
    EXPECT_FALSE(area_.take_fetch(kId, 1, 2001));
    const StagedFile f = area_.inspect(area_.staging_dir(kId), kId);
    EXPECT_EQ(f.fetches, 1u);
    EXPECT_EQ(f.last_fetch_at, 2000);
    EXPECT_EQ(f.expected_at, 1000);
}

TEST_F(IngestStaging, TheScanFindsStagingFoldersAndClaims) {
    const Cut c = cut(std::string(10, 'c'), 400);
    area_.stage_chunk(kId, chunk(c.payloads[0]));
    const ImageId other{"T01", "RGB", 7};
    area_.mark_expected(other, 1);
    ASSERT_TRUE(area_.claim(kId, 99));
    const auto scan = area_.scan();
    ASSERT_EQ(scan.files.size(), 1u);
    EXPECT_EQ(scan.files[0].id, other);
    ASSERT_EQ(scan.claims.size(), 1u);
    EXPECT_EQ(scan.claims[0].id, kId);
    EXPECT_EQ(scan.claims[0].at, 99);
}

}  // namespace
}  // namespace fg::ingest
