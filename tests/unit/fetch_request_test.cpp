// The fetch command (issue 14) as each source gives it: the JSON Command, the console
// words, and the checks they share (core/fetch_request.hpp): only a saved image's name
// under the storage root, indices in range.

#include "core/fetch_request.hpp"

#include <gtest/gtest.h>

#include "core/command_message.hpp"
#include "core/console_grammar.hpp"

namespace fg {
namespace {

op::Fetch fetch_of(std::string_view payload) {
    auto parsed = parse_command(payload);
    if (auto* bad = std::get_if<CommandRejection>(&parsed)) {
        ADD_FAILURE() << bad->error;
        return {};
    }
    const auto& msg = std::get<CommandMessage>(parsed);
    const auto* f = std::get_if<op::Fetch>(&msg.command);
    if (!f) ADD_FAILURE() << "not a fetch";
    return f ? *f : op::Fetch{};
}

std::string error_of(std::string_view payload) {
    auto parsed = parse_command(payload);
    if (auto* bad = std::get_if<CommandRejection>(&parsed)) return bad->error;
    return "<accepted>";
}

TEST(FetchRequest, AJsonFetchNamesTheFileAndOptionallyTheChunks) {
    EXPECT_EQ(fetch_of(R"({"cmd":"fetch","file":"RGB/1765572000123.jxl"})"),
              (op::Fetch{"RGB/1765572000123.jxl", {}}));
    EXPECT_EQ(fetch_of(R"({"cmd":"fetch","file":"RGB/1.jxl","chunks":[7,3,7],"id":"f1"})"),
              (op::Fetch{"RGB/1.jxl", {3, 7}}));
}

TEST(FetchRequest, ANameOutsideTheSavedImagesIsRefusedSayingWhatIsAllowed) {
    for (const char* file : {"../etc/passwd", "/etc/passwd", "RGB/../../x.jxl", "RGB/1.jxl/..",
                             "RGB/abc.jxl", "RGB/1.png", "", "panorama/RGB/1.jxl", "RGB//1.jxl"}) {
        const std::string payload = std::string(R"({"cmd":"fetch","file":")") + file + "\"}";
        const std::string e = error_of(payload);
        EXPECT_NE(e.find("\"file\" must be a saved image \"<CAMERA>/<ms>.jxl\""), std::string::npos)
            << file << ": " << e;
    }
}

TEST(FetchRequest, BadChunksAndMissingOrUnknownFieldsAreRefused) {
    EXPECT_NE(error_of(R"({"cmd":"fetch"})").find("fetch needs \"file\""), std::string::npos);
    EXPECT_NE(error_of(R"({"cmd":"fetch","file":"RGB/1.jxl","chunks":[-1]})").find("[0, "),
              std::string::npos);
    EXPECT_NE(error_of(R"({"cmd":"fetch","file":"RGB/1.jxl","chunks":"3"})")
                  .find("\"chunks\" must be an array of chunk indices"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"cmd":"fetch","file":"RGB/1.jxl","chunks":[1.5]})")
                  .find("\"chunks\" must be an array"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"cmd":"fetch","file":"RGB/1.jxl","heading":3})")
                  .find("unknown field \"heading\""),
              std::string::npos);
}

TEST(FetchRequest, TooManyChunksAreRefusedWithTheLimit) {
    std::vector<std::int64_t> many(kMaxFetchChunks + 1, 1);
    auto r = make_fetch("RGB/1.jxl", many);
    ASSERT_TRUE(std::holds_alternative<std::string>(r));
    EXPECT_NE(std::get<std::string>(r).find("at most 1024"), std::string::npos);
}

TEST(FetchRequest, TheConsoleTakesTheFileAndIndicesAsWords) {
    auto r = parse_fetch_words("  RGB/1.jxl 3, 7 ");
    ASSERT_TRUE(std::holds_alternative<op::Fetch>(r));
    EXPECT_EQ(std::get<op::Fetch>(r), (op::Fetch{"RGB/1.jxl", {3, 7}}));
    auto bad = parse_fetch_words("RGB/1.jxl three");
    ASSERT_TRUE(std::holds_alternative<std::string>(bad));
    EXPECT_NE(std::get<std::string>(bad).find("\"three\" is not a number"), std::string::npos);
    EXPECT_TRUE(std::holds_alternative<std::string>(parse_fetch_words("")));
}

TEST(FetchRequest, ACommandJsonRoundTripKeepsTheFileAndChunks) {
    const OperatorCommand c = op::Fetch{"NIR/42.jxl", {0, 5}};
    EXPECT_EQ(fetch_of(command_json(c, CommandId{std::string("x")})),
              (op::Fetch{"NIR/42.jxl", {0, 5}}));
}

}  // namespace
}  // namespace fg
