// catch_up: what a worker asks a tower to list, the Command it sends, and how it reads
// the answer (whichever worker of the group gets it).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "catch_up.hpp"
#include "ingest_config.hpp"

namespace fg::ingest {
namespace {

using namespace std::chrono_literals;

const CatchUpPolicy kPolicy{300s, 60s, 24h};
constexpr UnixMs kNow = 1'765'572'000'000;

TEST(IngestCatchUp, TheSpanRunsFromTheCursorOrTheHorizonToSettleAgo) {
    EXPECT_EQ(catch_up_span(std::nullopt, kPolicy, kNow), (Span{kNow - 86'400'000, kNow - 60'000}));
    EXPECT_EQ(catch_up_span(kNow - 120'000, kPolicy, kNow), (Span{kNow - 120'000, kNow - 60'000}));
    // Caught up to within the settle time: nothing to ask.
    EXPECT_EQ(catch_up_span(kNow - 60'000, kPolicy, kNow), std::nullopt);
    EXPECT_EQ(catch_up_span(kNow - 1'000, kPolicy, kNow), std::nullopt);
    EXPECT_FALSE((CatchUpPolicy{0s, 60s, 24h}.enabled()));
}

TEST(IngestCatchUp, TheCommandCarriesItsSpanInItsIdAndAnAge) {
    const auto j = nlohmann::json::parse(files_command(Span{100, 200}, kNow));
    EXPECT_EQ(j.at("cmd"), "files");
    EXPECT_EQ(j.at("since"), 100);
    EXPECT_EQ(j.at("until"), 200);
    EXPECT_EQ(j.at("limit"), kCatchUpPage);
    EXPECT_EQ(j.at("ts"), kNow);
    nlohmann::json ack = {
        {"id", j.at("id")}, {"ok", true}, {"files", {"RGB/150.jxl", "NIR/150.jxl"}}, {"next", 160}};
    const auto parsed = parse_files_ack(ack.dump());
    ASSERT_TRUE(parsed);
    EXPECT_EQ(parsed->span, (Span{100, 200}));
    EXPECT_TRUE(parsed->ok);
    EXPECT_EQ(parsed->files, (std::vector<std::string>{"RGB/150.jxl", "NIR/150.jxl"}));
    EXPECT_EQ(next_page(*parsed), (Span{160, 200}));
    ack["next"] = nullptr;
    EXPECT_EQ(next_page(*parse_files_ack(ack.dump())), std::nullopt);
}

TEST(IngestCatchUp, OtherAcksAreNotOursAndAConfusedAnswerCannotLoop) {
    EXPECT_EQ(parse_files_ack(R"({"id":"ingest:T01/RGB/1.jxl#1","ok":true})"), std::nullopt);
    EXPECT_EQ(parse_files_ack(R"({"id":"ingest-files:9:5:1","ok":true,"files":[]})"),
              std::nullopt);  // until before since
    EXPECT_EQ(parse_files_ack(R"({"id":"ingest-files:x:5:1","ok":true,"files":[]})"), std::nullopt);
    EXPECT_EQ(parse_files_ack("not json"), std::nullopt);

    const auto refused =
        parse_files_ack(R"({"id":"ingest-files:1:5:1","ok":false,"error":"unknown cmd"})");
    ASSERT_TRUE(refused);
    EXPECT_FALSE(refused->ok);
    EXPECT_EQ(refused->error, "unknown cmd");
    const auto no_list = parse_files_ack(R"({"id":"ingest-files:1:5:1","ok":true})");
    EXPECT_FALSE(no_list->ok);

    for (const int next : {1, 0, 5, 9}) {  // not strictly inside (since, until)
        const auto ack = parse_files_ack(R"({"id":"ingest-files:1:5:1","ok":true,"files":[],)"
                                         R"("next":)" +
                                         std::to_string(next) + "}");
        EXPECT_EQ(next_page(*ack), std::nullopt) << next;
    }
}

TEST(IngestCatchUp, TheIniSetsItAndRefusesBadValuesNamingTheUnit) {
    Settings s;
    apply_ini("[ingest]\ncatch_up_interval_s = 0\ncatch_up_settle_s = 5\ncatch_up_horizon_h = 2\n",
              "t.ini", s);
    EXPECT_FALSE(s.catch_up.enabled());
    EXPECT_EQ(s.catch_up.settle, 5s);
    EXPECT_EQ(s.catch_up.horizon, 2h);
    try {
        apply_ini("[ingest]\ncatch_up_horizon_h = -1\n", "t.ini", s);
        FAIL() << "a negative horizon was taken";
    } catch (const IngestError& e) {
        EXPECT_EQ(e.code(), 78);
        EXPECT_NE(std::string(e.what()).find("must be a number of hours in"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace fg::ingest
