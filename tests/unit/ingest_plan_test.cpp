// ingest_plan and ingest_layout: firegimbal-ingest's decisions and names.
#include "ingest_plan.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ingest_layout.hpp"
#include "ingest_metrics.hpp"

namespace fg::ingest {
namespace {

using namespace std::chrono_literals;

const ImageId kId{"T01", "RGB", 1765572000123};
const FetchPolicy kPolicy{true, 30s, 5};

TEST(IngestPlan, AFileWithEveryChunkIsClaimed) {
    StagedFile f{3, {0, 1, 2}, std::nullopt, 0, 0, std::nullopt};
    EXPECT_TRUE(std::holds_alternative<Claim>(decide(f, kPolicy, 0)));
}

TEST(IngestPlan, NothingIsFetchedBeforeFetchAfterOfQuiet) {
    StagedFile f{3, {0, 2}, 1000, 5000, 0, std::nullopt};
    EXPECT_TRUE(std::holds_alternative<Wait>(decide(f, kPolicy, 5000 + 29'999)));
    const auto a = decide(f, kPolicy, 5000 + 30'000);
    ASSERT_TRUE(std::holds_alternative<Fetch>(a));
    EXPECT_EQ(std::get<Fetch>(a).chunks, (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(std::get<Fetch>(a).attempt, 1u);
}

TEST(IngestPlan, ACamEventWithoutChunksFetchesTheWholeFile) {
    StagedFile f{std::nullopt, {}, 1000, 1000, 0, std::nullopt};
    const auto a = decide(f, kPolicy, 31'000);
    ASSERT_TRUE(std::holds_alternative<Fetch>(a));
    EXPECT_TRUE(std::get<Fetch>(a).chunks.empty());
}

TEST(IngestPlan, ChunksWithoutACamEventAreFetchedTooSinceTheLayoutSaysTheFileExists) {
    StagedFile f{4, {3}, std::nullopt, 1000, 0, std::nullopt};
    const auto a = decide(f, kPolicy, 31'000);
    ASSERT_TRUE(std::holds_alternative<Fetch>(a));
    EXPECT_EQ(std::get<Fetch>(a).chunks, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(IngestPlan, MoreMissingChunksThanACommandMayListFetchTheWholeFile) {
    StagedFile f{2000, {0}, 0, 0, 0, std::nullopt};
    const auto a = decide(f, kPolicy, 31'000);
    ASSERT_TRUE(std::holds_alternative<Fetch>(a));
    EXPECT_TRUE(std::get<Fetch>(a).chunks.empty());
}

TEST(IngestPlan, AtMostOneFetchPerFetchAfterAndGivenUpAfterTheLastAttemptsWait) {
    StagedFile f{2, {0}, 0, 0, 1, 40'000};
    EXPECT_TRUE(std::holds_alternative<Wait>(decide(f, kPolicy, 69'999)));
    const auto a = decide(f, kPolicy, 70'000);
    ASSERT_TRUE(std::holds_alternative<Fetch>(a));
    EXPECT_EQ(std::get<Fetch>(a).attempt, 2u);
    f.fetches = 5;
    EXPECT_TRUE(std::holds_alternative<Wait>(decide(f, kPolicy, 69'999)));
    EXPECT_TRUE(std::holds_alternative<GiveUp>(decide(f, kPolicy, 70'000)));
}

TEST(IngestPlan, WithFetchingOffAFileWaitsForEver) {
    StagedFile f{2, {0}, 0, 0, 0, std::nullopt};
    FetchPolicy off = kPolicy;
    off.enabled = false;
    EXPECT_TRUE(std::holds_alternative<Wait>(decide(f, off, 10'000'000)));
}

TEST(IngestPlan, AnEmptyStagingFolderWaits) {
    EXPECT_TRUE(std::holds_alternative<Wait>(decide(StagedFile{}, kPolicy, 10'000'000)));
}

TEST(IngestPlan, TheFetchCommandListsTheChunksOrNoneForTheWholeFile) {
    const auto j = nlohmann::json::parse(fetch_command(kId, {3, 7}, 2));
    EXPECT_EQ(j["cmd"], "fetch");
    EXPECT_EQ(j["file"], "RGB/1765572000123.jxl");
    EXPECT_EQ(j["chunks"], nlohmann::json::array({3, 7}));
    EXPECT_EQ(j["id"], "ingest:T01/RGB/1765572000123.jxl#2");
    EXPECT_FALSE(nlohmann::json::parse(fetch_command(kId, {}, 1)).contains("chunks"));
}

TEST(IngestPlan, ARefusedFetchAckNamesTheImageAndOthersAreNotOurs) {
    const auto ack = parse_fetch_ack(
        R"({"id":"ingest:T01/RGB/1765572000123.jxl#2","ok":false,"error":"no such file"})");
    ASSERT_TRUE(ack);
    EXPECT_EQ(ack->id, kId);
    EXPECT_FALSE(ack->ok);
    EXPECT_EQ(ack->error, "no such file");
    EXPECT_FALSE(parse_fetch_ack(R"({"id":"ctl-7","ok":false})"));
    EXPECT_FALSE(parse_fetch_ack("not json"));
}

TEST(IngestPlan, TopicsAreParsedAndForeignNamesRefused) {
    EXPECT_EQ(parse_topic("GGS/FWT/T01/CamEvent").kind, Topic::Kind::CamEvent);
    const Topic img = parse_topic("GGS/FWT/T01/Image/RGB");
    EXPECT_EQ(img.kind, Topic::Kind::Image);
    EXPECT_EQ(img.camera, "RGB");
    EXPECT_EQ(parse_topic("GGS/FWT/../Image/RGB").kind, Topic::Kind::Other);
    EXPECT_EQ(parse_topic("GGS/FWT/T01/Status").kind, Topic::Kind::Other);
    EXPECT_TRUE(chunk_topic_problem(img, kId).empty());
    EXPECT_FALSE(chunk_topic_problem(img, ImageId{"T02", "RGB", 1}).empty());
    EXPECT_FALSE(chunk_topic_problem(img, ImageId{"T01", "NIR", 1}).empty());
}

TEST(IngestPlan, SharedSubscriptionsCarryTheGroup) {
    const auto subs = subscriptions("station");
    EXPECT_EQ(subs[0], "$share/station/GGS/FWT/+/CamEvent");
    EXPECT_EQ(subs[1], "$share/station/GGS/FWT/+/Image/+");
    EXPECT_EQ(subscriptions("")[1], "GGS/FWT/+/Image/+");
    // Never shared: a broker sends retained messages to no shared subscription.
    EXPECT_EQ(subs.back(), "GGS/FWT/+/Availability");
    EXPECT_EQ(parse_topic("GGS/FWT/T01/Availability").kind, Topic::Kind::Availability);
}

TEST(IngestPlan, ACamEventNamesItsImageByIdOrTowerAndFile) {
    EXPECT_EQ(std::get<ImageId>(parse_cam_event(R"({"id":"T01/RGB/1765572000123.jxl"})")), kId);
    EXPECT_EQ(
        std::get<ImageId>(parse_cam_event(R"({"tower":"T01","file":"RGB/1765572000123.jxl"})")),
        kId);
    EXPECT_TRUE(std::holds_alternative<std::string>(parse_cam_event(R"({"id":"../x/1.jxl"})")));
}

TEST(IngestLayout, NamesReadBack) {
    EXPECT_EQ(archive_path(kId), "T01/RGB/1765572000123.jxl");
    EXPECT_EQ(staging_path(kId), ".ingest/T01/RGB/1765572000123");
    EXPECT_EQ(failed_path(kId), ".ingest/.failed/T01/RGB/1765572000123");
    const auto c = parse_chunk_file_name(chunk_file_name(7, 1835008));
    ASSERT_TRUE(c);
    EXPECT_EQ(c->index, 7u);
    EXPECT_EQ(c->offset, 1835008u);
    EXPECT_FALSE(parse_chunk_file_name(".7_0.chunk.a1B2c3.tmp"));
    EXPECT_EQ(parse_fetch_mark_name(fetch_mark_name(3)), 3u);
    EXPECT_FALSE(parse_fetch_mark_name("fetch-0"));
    const auto claim = parse_claim_name(claim_name(kId.ms, 1765572009999));
    ASSERT_TRUE(claim);
    EXPECT_EQ(claim->ms, kId.ms);
    EXPECT_EQ(claim->at, 1765572009999);
    EXPECT_FALSE(parse_staging_name("1765572000123.claim.1"));
}

TEST(IngestLayout, TheLayoutFileReadsBackAndADamagedOneIsRefused) {
    ChunkHeader h{kId.text(), 0, 4, 0, 812345, std::string(64, 'a')};
    const auto back = parse_layout(layout_text(h), kId.text());
    ASSERT_TRUE(back);
    EXPECT_TRUE(same_layout(*back, h));
    EXPECT_FALSE(parse_layout("{\"count\":4,", kId.text()));
    EXPECT_FALSE(parse_layout(R"({"count":0,"bytes":1,"sha256":"x"})", kId.text()));
}

TEST(IngestMetrics, EveryFamilyHasHelpTypeAndTheWorkerLabel) {
    CounterValues c;
    c.images_archived = 3;
    c.staged_files = 2;
    const std::string t = prometheus_text(c, "w\"1");
    EXPECT_NE(t.find("# TYPE firegimbal_ingest_images_archived_total counter\n"
                     "firegimbal_ingest_images_archived_total{worker=\"w\\\"1\"} 3\n"),
              std::string::npos)
        << t;
    EXPECT_NE(t.find("# TYPE firegimbal_ingest_staged_files gauge\n"), std::string::npos);
    EXPECT_EQ(t.back(), '\n');
}

}  // namespace
}  // namespace fg::ingest
