// core/preview_message: the Preview payload (a JSON header line, then the JPEG XL), and
// the CamEvent's "preview" field.

#include "core/preview_message.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/messages.hpp"

namespace fg {
namespace {

using namespace std::string_literals;

PreviewHeader sample() {
    return PreviewHeader{"T01/RGB/1765572000123.jxl", "RGB", 1765572000123, 534, 640, 0};
}

TEST(PreviewMessage, APayloadIsOneJsonHeaderLineThenTheCodestreamUnchanged) {
    const std::string jxl = "\xff\x0a\x00\x01\n\nbinary"s;  // newlines and NULs inside
    const std::string payload = preview_payload(sample(), jxl);
    const auto newline = payload.find('\n');
    const auto header = nlohmann::json::parse(payload.substr(0, newline));
    EXPECT_EQ(header.dump(),
              R"({"bytes":12,"camera":"RGB","height":640,"id":"T01/RGB/1765572000123.jxl",)"
              R"("timestamp":1765572000123,"width":534})");
    EXPECT_EQ(payload.substr(newline + 1), jxl);
}

TEST(PreviewMessage, APayloadParsesBackToItsHeaderAndCodestream) {
    const std::string jxl = "\xff\x0b\n codestream"s;
    const std::string payload = preview_payload(sample(), jxl);
    std::string error;
    const auto parsed = parse_preview_payload(payload, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->header.id, "T01/RGB/1765572000123.jxl");
    EXPECT_EQ(parsed->header.camera, "RGB");
    EXPECT_EQ(parsed->header.timestamp, 1765572000123);
    EXPECT_EQ(parsed->header.width, 534u);
    EXPECT_EQ(parsed->header.height, 640u);
    EXPECT_EQ(parsed->header.bytes, jxl.size());
    EXPECT_EQ(parsed->jxl, jxl);
}

TEST(PreviewMessage, APayloadWithoutAHeaderLineIsRefusedSayingWhatIsExpected) {
    std::string error;
    EXPECT_FALSE(parse_preview_payload("\xff\x0b just bytes", error));
    EXPECT_NE(error.find("no header line"), std::string::npos) << error;
}

TEST(PreviewMessage, AHeaderThatIsNotAJsonObjectIsRefused) {
    std::string error;
    EXPECT_FALSE(parse_preview_payload("[1,2]\nxx", error));
    EXPECT_EQ(error, "preview header: not a JSON object");
}

TEST(PreviewMessage, AMissingOrMistypedFieldIsNamed) {
    std::string error;
    EXPECT_FALSE(parse_preview_payload(R"({"id":"a","camera":"RGB","timestamp":1,"width":2})"
                                       "\nxx",
                                       error));
    EXPECT_EQ(error, "preview header: \"height\" must be an integer >= 0");
    EXPECT_FALSE(parse_preview_payload(R"({"id":7})"
                                       "\nxx",
                                       error));
    EXPECT_EQ(error, "preview header: \"id\" must be a string");
}

TEST(PreviewMessage, AnIdThatIsNotAnImageIdIsRefusedSoNoPathReachesAStation) {
    PreviewHeader h = sample();
    h.id = "T01/../../etc/passwd";
    std::string error;
    EXPECT_FALSE(parse_preview_payload(preview_payload(h, "xx"), error));
    EXPECT_EQ(error,
              "preview header: \"id\" must be <tower>/<camera>/<ms>.jxl (got "
              "\"T01/../../etc/passwd\")");
}

TEST(PreviewMessage, ACodestreamCutShortIsRefusedNamingBothLengths) {
    std::string payload = preview_payload(sample(), "0123456789");
    payload.pop_back();
    std::string error;
    EXPECT_FALSE(parse_preview_payload(payload, error));
    EXPECT_EQ(error, "preview: header says 10 bytes, 9 follow");
}

TEST(PreviewMessage, ACamEventCarriesPreviewTrueOnlyWhenAPreviewWasSentAndAsTheLastField) {
    CamEvent e;
    e.tower = "T01";
    e.camera = "RGB";
    e.file = "RGB/1.jxl";
    EXPECT_EQ(to_json(e).find("preview"), std::string::npos);
    e.preview = true;
    const auto j = nlohmann::ordered_json::parse(to_json(e));
    EXPECT_EQ(j.at("preview"), true);
    EXPECT_EQ((--j.end()).key(), "preview");
}

TEST(PreviewMessage, APreviewNamesItsImageByTheCamEventsId) {
    EXPECT_EQ(event_id("T01", "RGB/1765572000123.jxl"), "T01/RGB/1765572000123.jxl");
}

}  // namespace
}  // namespace fg
