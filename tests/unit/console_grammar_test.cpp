// The console's grammar (core/console_grammar): every command, whitespace, case,
// and the messages for what it does not understand.
#include "core/console_grammar.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fg {
namespace {

using namespace std::string_literals;

// The operator command a line parses to; fails the test when it is anything else.
OperatorCommand op_of(std::string_view line) {
    const ConsoleParse p = parse_console_line(line);
    const auto* c = std::get_if<ConsoleCommand>(&p);
    if (c == nullptr) {
        ADD_FAILURE() << "'" << line << "' refused: " << std::get<ConsoleError>(p).message;
        return op::Sweep{};
    }
    const auto* o = std::get_if<OperatorCommand>(c);
    if (o == nullptr) {
        ADD_FAILURE() << "'" << line << "' is not an operator command";
        return op::Sweep{};
    }
    return *o;
}

template <typename T>
bool is_console(std::string_view line) {
    const ConsoleParse p = parse_console_line(line);
    const auto* c = std::get_if<ConsoleCommand>(&p);
    return c != nullptr && std::holds_alternative<T>(*c);
}

// The error message ("" when the line was accepted).
std::string error_of(std::string_view line) {
    const ConsoleParse p = parse_console_line(line);
    const auto* e = std::get_if<ConsoleError>(&p);
    return e ? e->message : "";
}

double heading_of(std::string_view line) {
    const OperatorCommand c = op_of(line);
    const auto* p = std::get_if<op::Point>(&c);
    if (p == nullptr) {
        ADD_FAILURE() << "'" << line << "' is not point";
        return -1;
    }
    return p->heading_deg;
}

TEST(ConsoleGrammar, EveryConsoleCommand) {
    EXPECT_TRUE(is_console<console::Status>("status"));
    EXPECT_TRUE(is_console<console::Help>("help"));
    EXPECT_TRUE(is_console<console::Quit>("quit"));
    EXPECT_TRUE(is_console<console::Empty>(""));
}

TEST(ConsoleGrammar, EveryOperatorCommand) {
    EXPECT_TRUE(std::holds_alternative<op::Sweep>(op_of("sweep")));
    EXPECT_TRUE(std::holds_alternative<op::Pause>(op_of("pause")));
    EXPECT_TRUE(std::holds_alternative<op::Capture>(op_of("capture")));
    EXPECT_TRUE(std::holds_alternative<op::Init>(op_of("init")));
    EXPECT_DOUBLE_EQ(heading_of("point 200"), 200.0);
    const OperatorCommand raw = op_of("raw kd12.5");
    ASSERT_TRUE(std::holds_alternative<op::Raw>(raw));
    EXPECT_EQ(std::get<op::Raw>(raw).line, "kd12.5");
}

TEST(ConsoleGrammar, HeadingsAsDecimalNumbers) {
    EXPECT_DOUBLE_EQ(heading_of("point 0"), 0.0);
    EXPECT_DOUBLE_EQ(heading_of("point 359.99"), 359.99);
    EXPECT_DOUBLE_EQ(heading_of("point .5"), 0.5);
    EXPECT_DOUBLE_EQ(heading_of("point 1.5e2"), 150.0);
    // The range is Daemon::execute's to check (one message for every source).
    EXPECT_DOUBLE_EQ(heading_of("point 400"), 400.0);
    EXPECT_DOUBLE_EQ(heading_of("point -5"), -5.0);
}

TEST(ConsoleGrammar, WhitespaceAroundAndBetween) {
    EXPECT_DOUBLE_EQ(heading_of("   point\t\t200   "), 200.0);
    EXPECT_DOUBLE_EQ(heading_of("point 200\r"), 200.0);
    EXPECT_DOUBLE_EQ(heading_of("point 200\r\n"), 200.0);
    EXPECT_TRUE(is_console<console::Status>("\tstatus \r\n"));
    EXPECT_TRUE(is_console<console::Empty>("  \t \r\n"));
    EXPECT_TRUE(std::holds_alternative<op::Sweep>(op_of(" sweep ")));
}

TEST(ConsoleGrammar, KeywordsIgnoreCase) {
    EXPECT_TRUE(is_console<console::Status>("STATUS"));
    EXPECT_TRUE(is_console<console::Quit>("Quit"));
    EXPECT_TRUE(std::holds_alternative<op::Pause>(op_of("pAuSe")));
    EXPECT_DOUBLE_EQ(heading_of("POINT 12"), 12.0);
    // The raw line keeps its case: the controller's commands are case-sensitive.
    EXPECT_EQ(std::get<op::Raw>(op_of("RAW Ud56")).line, "Ud56");
}

TEST(ConsoleGrammar, RawKeepsInnerSpacesAndTrimsTheEnds) {
    EXPECT_EQ(std::get<op::Raw>(op_of("raw   a b  c  \r")).line, "a b  c");
}

TEST(ConsoleGrammar, UnknownWordIsNamedAndTheCommandsListed) {
    const std::string e = error_of("jump 20");
    EXPECT_NE(e.find("unknown command 'jump'"), std::string::npos) << e;
    for (const char* w :
         {"status", "point HDG", "sweep", "pause", "capture", "init", "raw CMD", "help", "quit"}) {
        EXPECT_NE(e.find(w), std::string::npos) << w << " missing from: " << e;
    }
}

TEST(ConsoleGrammar, KeywordMustBeAWholeWord) {
    EXPECT_NE(error_of("points 20").find("unknown command 'points'"), std::string::npos);
    EXPECT_NE(error_of("statusx").find("'statusx'"), std::string::npos);
    EXPECT_NE(error_of("sweep2").find("'sweep2'"), std::string::npos);
}

TEST(ConsoleGrammar, PointWithoutOrWithABadHeading) {
    EXPECT_NE(error_of("point").find("'point' needs a heading"), std::string::npos);
    EXPECT_NE(error_of("point   ").find("'point' needs a heading"), std::string::npos);
    for (const char* bad : {"point abc", "point 20x", "point 1,5", "point 200 300", "point nan",
                            "point inf", "point -inf", "point 1e999"}) {
        const std::string e = error_of(bad);
        EXPECT_NE(e.find("is not a heading"), std::string::npos) << bad << ": " << e;
        EXPECT_NE(e.find("[0, 360)"), std::string::npos) << bad << ": " << e;
    }
    EXPECT_NE(error_of("point abc").find("'abc'"), std::string::npos);
}

TEST(ConsoleGrammar, CommandsWithoutArgumentsRefuseOne) {
    for (const char* w : {"status", "sweep", "pause", "capture", "init", "help", "quit"}) {
        const std::string e = error_of(std::string(w) + " now");
        EXPECT_NE(e.find("'"s + w + "' takes no argument, got 'now'"), std::string::npos) << e;
    }
}

TEST(ConsoleGrammar, RawWithoutALine) {
    EXPECT_NE(error_of("raw").find("'raw' needs the line"), std::string::npos);
    EXPECT_NE(error_of("raw \t ").find("'raw' needs the line"), std::string::npos);
}

TEST(ConsoleGrammar, ControlBytesAreEscapedInMessages) {
    const std::string e = error_of("\x1b[2Jfoo\x80");
    EXPECT_EQ(e.find('\x1b'), std::string::npos) << e;
    EXPECT_NE(e.find("'\\x1B[2Jfoo\\x80'"), std::string::npos) << e;
}

TEST(ConsoleGrammar, LongWordsAreCutInMessages) {
    const std::string e = error_of(std::string(500, 'z'));
    EXPECT_LT(e.size(), 200u);
    EXPECT_NE(e.find("zzz...'"), std::string::npos) << e;
}

TEST(ConsoleGrammar, HelpListsEveryCommand) {
    const std::string& h = console_help();
    for (const char* w :
         {"status", "point HDG", "sweep", "pause", "capture", "init", "raw CMD", "help", "quit"}) {
        EXPECT_NE(h.find("  "s + w), std::string::npos) << w;
    }
}

TEST(ConsoleStatusText, ShowsModeTargetTelemetryAndCounters) {
    StatusReport s;
    s.tower = "T01";
    s.version = "0.1.0";
    s.mode = "point";
    s.target_heading = 200.0;
    MotorTelemetry t;
    t.hdg = 199.5;
    t.temp = 21.25;
    s.telemetry = t;
    s.serial_open = true;
    s.cameras_online = {{"NIR", false}, {"RGB", true}};
    s.queue_depths = {{"RGB", 3}};
    s.counters.frames_saved = 42;
    s.last_error = "camera NIR: lost";
    const std::string text = console_status_text(s);
    EXPECT_NE(text.find("tower T01"), std::string::npos) << text;
    EXPECT_NE(text.find("mode point, target 200.00 deg"), std::string::npos) << text;
    EXPECT_NE(text.find("heading 199.50 deg"), std::string::npos) << text;
    EXPECT_NE(text.find("temp 21.2"), std::string::npos) << text;
    EXPECT_NE(text.find("serial open; cameras: NIR offline, RGB online"), std::string::npos)
        << text;
    EXPECT_NE(text.find("queues: RGB 3"), std::string::npos) << text;
    EXPECT_NE(text.find("frames saved 42"), std::string::npos) << text;
    EXPECT_NE(text.find("last error: camera NIR: lost"), std::string::npos) << text;
}

TEST(ConsoleStatusText, SweepHasNoTargetAndNoTelemetryYet) {
    StatusReport s;
    s.mode = "sweep";
    const std::string text = console_status_text(s);
    EXPECT_NE(text.find("mode sweep\n"), std::string::npos) << text;
    EXPECT_NE(text.find("telemetry: none yet"), std::string::npos) << text;
    EXPECT_NE(text.find("last error: none"), std::string::npos) << text;
}

}  // namespace
}  // namespace fg
