// The `files` command (core/file_listing.hpp): its page of the retention index, its
// fields over JSON and on the console, its answer in the CommandAck and back.

#include "core/file_listing.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/command_message.hpp"
#include "core/console_grammar.hpp"

namespace fg {
namespace {

ImageIndex index_of(const std::vector<std::pair<UnixMs, std::string>>& images) {
    ImageIndex index;
    for (const auto& [t, camera] : images)
        index.add(ImageKey{t, camera}, ImageEntry{100, false});
    return index;
}

op::Files request(UnixMs since, std::optional<UnixMs> until, std::uint32_t limit) {
    return std::get<op::Files>(make_files(since, until, limit));
}

const ImageIndex kIndex =
    index_of({{10, "RGB"}, {10, "NIR"}, {20, "RGB"}, {20, "NIR"}, {30, "RGB"}, {40, "NIR"}});

TEST(FileListing, ListsOldestFirstWithinTheSpan) {
    EXPECT_EQ(list_files(kIndex.entries(), request(0, std::nullopt, 1000)),
              (FileListing{{"NIR/10.jxl", "RGB/10.jxl", "NIR/20.jxl", "RGB/20.jxl", "RGB/30.jxl",
                            "NIR/40.jxl"},
                           std::nullopt}));
    EXPECT_EQ(list_files(kIndex.entries(), request(20, 40, 1000)),
              (FileListing{{"NIR/20.jxl", "RGB/20.jxl", "RGB/30.jxl"}, std::nullopt}));
    EXPECT_EQ(list_files(kIndex.entries(), request(41, std::nullopt, 1000)), FileListing{});
    EXPECT_EQ(list_files(kIndex.entries(), request(15, 15, 1000)), FileListing{});
}

TEST(FileListing, APageNeverSplitsACaptureTimeAndNamesWhereTheNextStarts) {
    // Limit 3 falls inside time 20: both of its cameras stay on the first page.
    EXPECT_EQ(list_files(kIndex.entries(), request(0, std::nullopt, 3)),
              (FileListing{{"NIR/10.jxl", "RGB/10.jxl", "NIR/20.jxl", "RGB/20.jxl"}, 30}));
    EXPECT_EQ(list_files(kIndex.entries(), request(30, std::nullopt, 1)),
              (FileListing{{"RGB/30.jxl"}, 40}));
    EXPECT_EQ(list_files(kIndex.entries(), request(40, std::nullopt, 1)),
              (FileListing{{"NIR/40.jxl"}, std::nullopt}));
    // Full exactly at the span's end: nothing more inside it.
    EXPECT_EQ(list_files(kIndex.entries(), request(30, 40, 1)),
              (FileListing{{"RGB/30.jxl"}, std::nullopt}));
}

TEST(FileListing, BadFieldsAreRefusedNamingThemAndWhatIsAllowed) {
    EXPECT_NE(std::get<std::string>(make_files(-1, std::nullopt, 5)).find("\"since\" must be"),
              std::string::npos);
    EXPECT_NE(std::get<std::string>(make_files(5, 4, 5)).find("\"until\" (4) is before"),
              std::string::npos);
    EXPECT_NE(std::get<std::string>(make_files(0, std::nullopt, 0)).find("allowed: 1 to 1000"),
              std::string::npos);
    EXPECT_NE(std::get<std::string>(make_files(0, std::nullopt, 1001)).find("\"limit\" holds 1001"),
              std::string::npos);
}

TEST(FileListing, TheJsonCommandTakesOptionalSinceUntilAndLimit) {
    const auto whole = std::get<CommandMessage>(parse_command(R"({"cmd":"files"})"));
    EXPECT_EQ(std::get<op::Files>(whole.command), (op::Files{0, std::nullopt, 500}));
    const auto span = std::get<CommandMessage>(
        parse_command(R"({"cmd":"files","since":5,"until":9,"limit":2,"id":"a"})"));
    EXPECT_EQ(std::get<op::Files>(span.command), (op::Files{5, 9, 2}));
    const auto again = std::get<CommandMessage>(parse_command(command_json(span.command, span.id)));
    EXPECT_EQ(std::get<op::Files>(again.command), (op::Files{5, 9, 2}));

    const std::map<std::string, std::string> refused = {
        {R"({"cmd":"files","since":"5"})", R"("since" must be an integer of Unix milliseconds)"},
        {R"({"cmd":"files","limit":2.5})", R"("limit" must be an integer from 1 to 1000)"},
        {R"({"cmd":"files","chunks":[1]})", R"(unknown field "chunks" for cmd "files")"},
        {R"({"cmd":"files","since":-3})", R"("since" must be Unix milliseconds >= 0)"},
    };
    for (const auto& [payload, why] : refused) {
        const auto r = parse_command(payload);
        ASSERT_TRUE(std::holds_alternative<CommandRejection>(r)) << payload;
        EXPECT_NE(std::get<CommandRejection>(r).error.find(why), std::string::npos)
            << payload << ": " << std::get<CommandRejection>(r).error;
    }
}

TEST(FileListing, TheAckCarriesTheNamesAndNextAndReadsBack) {
    CommandResult r;
    r.listing = FileListing{{"RGB/1.jxl", "NIR/2.jxl"}, 3};
    const std::string ack = ack_json(CommandId{std::string("l")}, r);
    EXPECT_EQ(ack, R"({"id":"l","ok":true,"files":["RGB/1.jxl","NIR/2.jxl"],"next":3})");
    EXPECT_EQ(parse_ack(ack)->listing, r.listing);
    r.listing->next.reset();
    EXPECT_EQ(nlohmann::json::parse(ack_json(CommandId{}, r)).at("next"), nullptr);
    EXPECT_EQ(parse_ack(R"({"id":"l","ok":true})")->listing, std::nullopt);
    // A refusal lists nothing, whatever the result held.
    r.ok = false;
    r.error = "no";
    EXPECT_EQ(ack_json(CommandId{}, r), R"({"id":null,"ok":false,"error":"no"})");
}

TEST(FileListing, TheConsoleTakesSinceAndUntilAndPrintsOneNameALine) {
    const auto parsed = parse_console_line("files 10 20");
    const auto& cc = std::get<ConsoleCommand>(parsed);
    EXPECT_EQ(std::get<op::Files>(std::get<OperatorCommand>(cc)), (op::Files{10, 20, 500}));
    EXPECT_EQ(std::get<op::Files>(
                  std::get<OperatorCommand>(std::get<ConsoleCommand>(parse_console_line("files")))),
              (op::Files{0, std::nullopt, 500}));
    const auto bad = parse_console_line("files soon");
    ASSERT_TRUE(std::holds_alternative<ConsoleError>(bad));
    EXPECT_NE(std::get<ConsoleError>(bad).message.find("SINCE 'soon' is not a number"),
              std::string::npos);
    EXPECT_TRUE(std::holds_alternative<ConsoleError>(parse_console_line("files 1 2 3")));
    EXPECT_EQ(listing_text(FileListing{{"RGB/1.jxl"}, std::nullopt}), "RGB/1.jxl\n1 file\n");
    EXPECT_EQ(listing_text(FileListing{{"RGB/1.jxl", "NIR/1.jxl"}, 7}),
              "RGB/1.jxl\nNIR/1.jxl\n2 files; more from 7: files 7\n");
}

TEST(FileListing, ArgumentsAlreadySplitAreTakenWordForWord) {
    using Words = std::vector<std::string_view>;
    EXPECT_EQ(std::get<op::Files>(parse_files_words(Words{"10", "20"})), (op::Files{10, 20, 500}));
    // firegimbalctl's one argument "10 20" is one word, not two numbers.
    const auto joined = parse_files_words(Words{"10 20"});
    ASSERT_TRUE(std::holds_alternative<std::string>(joined));
    EXPECT_NE(std::get<std::string>(joined).find("SINCE '10 20' is not a number"),
              std::string::npos);
    EXPECT_TRUE(std::holds_alternative<std::string>(parse_files_words(Words{"1", "2", "3"})));
}

}  // namespace
}  // namespace fg
