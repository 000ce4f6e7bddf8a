// The one vocabulary of operator commands (core/operator_command.hpp): every
// parser and help text is written from command_table().
#include "core/operator_command.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/command_message.hpp"
#include "core/console_grammar.hpp"

namespace fg {
namespace {

TEST(CommandTable, EveryRowMakesTheCommandItNames) {
    std::set<std::string_view> names;
    for (const CommandSpec& spec : command_table()) {
        const OperatorCommand made = spec.make(12.0, "p");
        EXPECT_EQ(command_name(made), spec.name);
        EXPECT_EQ(&command_spec(made), &spec);
        EXPECT_TRUE(names.insert(spec.name).second) << "twice: " << spec.name;
        EXPECT_FALSE(spec.help.empty()) << spec.name;
    }
    EXPECT_EQ(names.size(), std::variant_size_v<OperatorCommand>);
}

TEST(CommandTable, OnlyTheListingOnlyReads) {
    std::set<std::string_view> reading;
    for (const CommandSpec& spec : command_table())
        if (only_reads(spec.make(12.0, "p"))) reading.insert(spec.name);
    EXPECT_EQ(reading, std::set<std::string_view>{"files"});
}

TEST(CommandTable, WordsAreFoundExactlyOrIgnoringCaseOnRequest) {
    ASSERT_NE(find_command("init"), nullptr);
    EXPECT_EQ(find_command("init")->name, "init");
    EXPECT_EQ(find_command("INIT"), nullptr);
    ASSERT_NE(find_command("INIT", true), nullptr);
    EXPECT_EQ(find_command("INIT", true)->name, "init");
    EXPECT_EQ(find_command("ini", true), nullptr);
    EXPECT_EQ(find_command("", true), nullptr);
}

TEST(CommandTable, ListsShowTheArgumentsAndLeaveOutConsoleOnlyCommandsForMqtt) {
    EXPECT_EQ(command_list(true, false), "point, sweep, pause, capture, init, fetch, files");
    EXPECT_EQ(command_list(false, true),
              "point HDG, sweep, pause, capture, init, raw CMD, fetch FILE [CHUNK...], files "
              "[SINCE [UNTIL]]");
}

TEST(CommandTable, TheConsoleAndTheCommandJsonAcceptEveryRowTheyShould) {
    for (const CommandSpec& spec : command_table()) {
        const std::string word(spec.name);
        const bool file = spec.arg == CommandArg::File;
        const std::string line = word + (spec.arg == CommandArg::None ? ""
                                         : file                       ? " RGB/1.jxl 3"
                                                                      : " 12");
        const auto console = parse_console_line(line);
        ASSERT_TRUE(std::holds_alternative<ConsoleCommand>(console)) << line;
        const auto& cc = std::get<ConsoleCommand>(console);
        ASSERT_TRUE(std::holds_alternative<OperatorCommand>(cc)) << line;
        EXPECT_EQ(command_name(std::get<OperatorCommand>(cc)), spec.name);

        const std::string json = "{\"cmd\":\"" + word + "\"" +
                                 (spec.takes_heading() ? ",\"heading\":12" : "") +
                                 (file ? ",\"file\":\"RGB/1.jxl\"" : "") + "}";
        const auto parsed = parse_command(json);
        EXPECT_EQ(std::holds_alternative<CommandMessage>(parsed), spec.over_mqtt) << json;
    }
}

TEST(CommandTable, EveryHelpTextComesFromTheTable) {
    for (const CommandSpec& spec : command_table())
        EXPECT_NE(console_help().find(std::string(spec.help)), std::string::npos) << spec.name;
}

}  // namespace
}  // namespace fg
