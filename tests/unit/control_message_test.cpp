// The plain control topics ControlCode and TargetHDG (DESIGN.md 2.5).
#include "core/control_message.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fg {
namespace {

using namespace std::string_literals;

// The error message for a payload expected to be rejected ("" if it was accepted).
std::string code_error(std::string_view payload) {
    auto r = parse_control_code(payload);
    const auto* e = std::get_if<ControlError>(&r);
    return e ? e->message : "";
}

std::string heading_error(std::string_view payload) {
    auto r = parse_target_heading(payload);
    const auto* e = std::get_if<ControlError>(&r);
    return e ? e->message : "";
}

TEST(ControlCode, AcceptsZeroAndOne) {
    EXPECT_EQ(std::get<int>(parse_control_code("0")), 0);
    EXPECT_EQ(std::get<int>(parse_control_code("1")), 1);
}

TEST(ControlCode, IgnoresSurroundingWhitespace) {
    EXPECT_EQ(std::get<int>(parse_control_code(" 1\r\n")), 1);
    EXPECT_EQ(std::get<int>(parse_control_code("\t0 ")), 0);
}

TEST(ControlCode, ErrorNamesTopicPayloadAndWhatIsAllowed) {
    const std::string e = code_error("2");
    EXPECT_NE(e.find("ControlCode"), std::string::npos) << e;
    EXPECT_NE(e.find("\"2\""), std::string::npos) << e;
    EXPECT_NE(e.find("0 (automatic sweep) or 1"), std::string::npos) << e;
}

TEST(ControlCode, RejectsEveryOtherPayload) {
    for (const std::string& p : {""s, "   "s, "2"s, "-1"s, "01"s, "1.0"s, "10"s, "one"s, "1x"s,
                                 "1 1"s, "+1"s, "0x1"s, "nan"s, "inf"s, "true"s}) {
        EXPECT_NE(code_error(p), "") << "accepted \"" << p << "\"";
    }
}

TEST(ControlCode, RejectsEmptyAndSaysSo) {
    EXPECT_NE(code_error("").find("is empty"), std::string::npos);
    EXPECT_NE(code_error(" \n").find("is empty"), std::string::npos);
}

TEST(ControlCode, RejectsControlCharactersAndInvalidUtf8) {
    EXPECT_NE(code_error("1\0"s).find("control character"), std::string::npos);
    EXPECT_NE(code_error("\x1b[1").find("control character"), std::string::npos);
    EXPECT_NE(code_error("1\x7f").find("control character"), std::string::npos);
    EXPECT_NE(code_error("1\xff").find("not valid UTF-8"), std::string::npos);
    EXPECT_NE(code_error("\xc3").find("not valid UTF-8"), std::string::npos);  // cut short
}

TEST(ControlCode, RejectsOverlongPayloadWithoutEchoingItAll) {
    const std::string p = std::string(60, ' ') + "1" + std::string(4, ' ');  // 65 bytes
    const std::string e = code_error(p);
    EXPECT_NE(e.find("too long (65 bytes, at most 64)"), std::string::npos) << e;
    EXPECT_NE(e.find("..."), std::string::npos) << e;
    EXPECT_LT(e.size(), 200u);
    EXPECT_EQ(std::get<int>(parse_control_code(p.substr(1))), 1);  // 64 bytes is fine
}

TEST(TargetHeading, AcceptsDecimalsInRange) {
    EXPECT_DOUBLE_EQ(std::get<double>(parse_target_heading("0")), 0.0);
    EXPECT_DOUBLE_EQ(std::get<double>(parse_target_heading("123.4")), 123.4);
    EXPECT_DOUBLE_EQ(std::get<double>(parse_target_heading(" 359.999\n")), 359.999);
    EXPECT_DOUBLE_EQ(std::get<double>(parse_target_heading("007")), 7.0);
    EXPECT_DOUBLE_EQ(std::get<double>(parse_target_heading("90.000")), 90.0);
}

TEST(TargetHeading, RejectsOutOfRangeNamingTheRange) {
    for (const char* p : {"360", "360.0", "361", "1000000", "359.99999999999999999"}) {
        const std::string e = heading_error(p);
        EXPECT_NE(e.find("out of range"), std::string::npos) << p << ": " << e;
        EXPECT_NE(e.find("[0, 360)"), std::string::npos) << e;
        EXPECT_NE(e.find("TargetHDG"), std::string::npos) << e;
    }
}

TEST(TargetHeading, RejectsAnythingButPlainDecimals) {
    for (const char* p : {"-1", "-0", "+5", "abc", "12a", "12.5.1", "1e2", "0x10", ".5", "5.",
                          "nan", "NaN", "inf", "-inf", "infinity", "1,5", "12 3", "١٢"}) {
        const std::string e = heading_error(p);
        EXPECT_NE(e, "") << "accepted \"" << p << "\"";
        EXPECT_NE(e.find("decimal"), std::string::npos) << p << ": " << e;
    }
}

TEST(TargetHeading, RejectsEmptyControlCharsInvalidUtf8AndOverlong) {
    EXPECT_NE(heading_error("").find("is empty"), std::string::npos);
    EXPECT_NE(heading_error("12\t3").find("control character"), std::string::npos);
    EXPECT_NE(heading_error("12\0"s).find("control character"), std::string::npos);
    EXPECT_NE(heading_error("\xed\xa0\x80").find("not valid UTF-8"),
              std::string::npos);  // surrogate
    EXPECT_NE(heading_error("\xc0\xb1").find("not valid UTF-8"),
              std::string::npos);  // overlong '1'
    EXPECT_NE(heading_error("1" + std::string(64, '0')).find("too long"), std::string::npos);
}

TEST(EscapePayload, KeepsPrintableAsciiAndEscapesTheRest) {
    EXPECT_EQ(escape_payload("12.5"), "12.5");
    EXPECT_EQ(escape_payload("a\"b\\c"), "a\\\"b\\\\c");
    EXPECT_EQ(escape_payload("\n\xff"), "\\x0A\\xFF");
    EXPECT_EQ(escape_payload("abcdef", 3), "abc...");
}

TEST(EscapePayload, ErrorsNeverCarryRawControlBytes) {
    const std::string e = heading_error("\x1b[2J\x07");
    for (char c : e)
        EXPECT_GE(static_cast<unsigned char>(c), 0x20) << e;
    EXPECT_NE(e.find("\\x1B[2J\\x07"), std::string::npos) << e;
}

}  // namespace
}  // namespace fg
