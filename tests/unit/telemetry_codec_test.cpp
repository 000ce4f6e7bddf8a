// Telemetry codec: every rejection rule of DESIGN.md 2.3, boundaries, CRLF and round trip.
#include "core/telemetry_codec.hpp"

#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

namespace fg {
namespace {

// A typical line from the controller (hdg is field 8, humid 10, temp 11).
const std::vector<std::string> kGood = {"$", "1200",   "-3", "150",   "0",     "1",
                                        "2", "123.45", "0",  "45.50", "21.25", "128"};

std::string join(const std::vector<std::string>& fields) {
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i)
        out += (i ? ";" : "") + fields[i];
    return out;
}

// The good line with 1-based wire field `number` replaced by `value`.
std::string with_field(std::size_t number, const std::string& value) {
    auto fields = kGood;
    fields.at(number - 1) = value;
    return join(fields);
}

MotorTelemetry accept(const std::string& line) {
    const auto parsed = parse_telemetry(line);
    if (const auto* r = std::get_if<TelemetryRejection>(&parsed)) {
        ADD_FAILURE() << "rejected '" << line << "': " << r->message;
        return {};
    }
    return std::get<MotorTelemetry>(parsed);
}

TelemetryRejection rejection(const std::string& line) {
    const auto parsed = parse_telemetry(line);
    if (!std::holds_alternative<TelemetryRejection>(parsed)) {
        ADD_FAILURE() << "accepted '" << line << "'";
        return {TelemetryFault::TooLong, "", ""};
    }
    return std::get<TelemetryRejection>(parsed);
}

// The fault kind, the field name, and a message naming the field and the text found.
void expect_rejected(const std::string& line, TelemetryFault fault, const std::string& field,
                     const std::string& text) {
    const auto r = rejection(line);
    EXPECT_EQ(r.fault, fault) << r.message;
    EXPECT_EQ(r.field, field) << r.message;
    EXPECT_NE(r.message.find("(" + field + ")"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("'" + text + "'"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("allowed"), std::string::npos) << r.message;
}

TEST(TelemetryCodec, ParsesEveryFieldOfAGoodLine) {
    const auto t = accept(join(kGood));
    EXPECT_EQ(t.Xenc, 1200);
    EXPECT_EQ(t.Xerr, -3);
    EXPECT_EQ(t.sgt_val, 150);
    EXPECT_EQ(t.sgt_stat, 0);
    EXPECT_EQ(t.is_moving, 1);
    EXPECT_EQ(t.control_status, 2);
    EXPECT_DOUBLE_EQ(t.hdg, 123.45);
    EXPECT_EQ(t.deviation_warn, 0);
    EXPECT_DOUBLE_EQ(t.humid, 45.5);
    EXPECT_DOUBLE_EQ(t.temp, 21.25);
    EXPECT_EQ(t.fan_pwm, 128);
}

TEST(TelemetryCodec, AcceptsHeadingBoundaries) {
    EXPECT_EQ(accept(with_field(8, "0")).hdg, 0.0);
    EXPECT_EQ(accept(with_field(8, "0.00")).hdg, 0.0);
    EXPECT_EQ(accept(with_field(8, "360")).hdg, 360.0);
    EXPECT_EQ(accept(with_field(8, "360.00")).hdg, 360.0);
}

TEST(TelemetryCodec, AcceptsIntegerLimitsNegativesAndExponents) {
    EXPECT_EQ(accept(with_field(2, "2147483647")).Xenc, INT32_MAX);
    EXPECT_EQ(accept(with_field(2, "-2147483648")).Xenc, INT32_MIN);
    EXPECT_EQ(accept(with_field(3, "-2147483648")).Xerr, INT32_MIN);
    EXPECT_EQ(accept(with_field(3, "2147483647")).Xerr, INT32_MAX);
    EXPECT_EQ(accept(with_field(4, "-65535")).sgt_val, -65535);
    EXPECT_EQ(accept(with_field(4, "65535")).sgt_val, 65535);
    EXPECT_EQ(accept(with_field(7, "-32768")).control_status, -32768);
    EXPECT_EQ(accept(with_field(7, "32767")).control_status, 32767);
    EXPECT_EQ(accept(with_field(12, "0")).fan_pwm, 0);
    EXPECT_EQ(accept(with_field(12, "1000000")).fan_pwm, 1000000);
    EXPECT_DOUBLE_EQ(accept(with_field(11, "-12.5")).temp, -12.5);
    EXPECT_DOUBLE_EQ(accept(with_field(10, "4.55e1")).humid, 45.5);
}

TEST(TelemetryCodec, FlagsAcceptZeroAndOne) {
    for (const char* v : {"0", "1"}) {
        auto fields = kGood;
        fields[4] = fields[5] = fields[8] = v;
        const auto t = accept(join(fields));
        const int want = v[0] - '0';
        EXPECT_EQ(t.sgt_stat, want);
        EXPECT_EQ(t.is_moving, want);
        EXPECT_EQ(t.deviation_warn, want);
    }
}

TEST(TelemetryCodec, ToleratesTrailingCarriageReturn) {
    EXPECT_EQ(accept(join(kGood) + "\r"), accept(join(kGood)));
}

TEST(TelemetryCodec, RejectsCarriageReturnInsideALine) {
    expect_rejected(with_field(8, "12\r3"), TelemetryFault::NotANumber, "hdg", "12\\x0d3");
}

TEST(TelemetryCodec, RejectsWrongFieldCount) {
    const std::vector<std::string> lines = {join({kGood.begin(), kGood.end() - 1}),
                                            join(kGood) + ";5", "", "$", join(kGood) + ";"};
    for (const auto& line : lines) {
        const auto r = rejection(line);
        EXPECT_EQ(r.fault, TelemetryFault::FieldCount) << line;
        EXPECT_EQ(r.field, "line");
        EXPECT_NE(r.message.find("allowed exactly 12"), std::string::npos) << r.message;
    }
    EXPECT_NE(rejection(join(kGood) + ";5").message.find("has 13"), std::string::npos);
}

TEST(TelemetryCodec, RejectsFirstFieldOtherThanDollar) {
    for (const char* first : {"#", "$$", " $", "", "S"}) {
        expect_rejected(with_field(1, first), TelemetryFault::NoDollar, "$", first);
    }
}

TEST(TelemetryCodec, RejectsIntegerFieldsThatDoNotParseWhole) {
    expect_rejected(with_field(2, "12abc"), TelemetryFault::NotANumber, "Xenc", "12abc");
    expect_rejected(with_field(3, "+5"), TelemetryFault::NotANumber, "Xerr", "+5");
    expect_rejected(with_field(4, " 5"), TelemetryFault::NotANumber, "sgt_val", " 5");
    expect_rejected(with_field(7, ""), TelemetryFault::NotANumber, "control_status", "");
    expect_rejected(with_field(12, "1.5"), TelemetryFault::NotANumber, "fan_pwm", "1.5");
    expect_rejected(with_field(12, "0x10"), TelemetryFault::NotANumber, "fan_pwm", "0x10");
    expect_rejected(with_field(2, "1e3"), TelemetryFault::NotANumber, "Xenc", "1e3");
    expect_rejected(with_field(2, "-"), TelemetryFault::NotANumber, "Xenc", "-");
}

TEST(TelemetryCodec, RejectsDecimalFieldsThatDoNotParseWhole) {
    expect_rejected(with_field(8, "12.5deg"), TelemetryFault::NotANumber, "hdg", "12.5deg");
    expect_rejected(with_field(10, "+45.5"), TelemetryFault::NotANumber, "humid", "+45.5");
    expect_rejected(with_field(11, "21.25 "), TelemetryFault::NotANumber, "temp", "21.25 ");
    expect_rejected(with_field(11, "21,25"), TelemetryFault::NotANumber, "temp", "21,25");
}

TEST(TelemetryCodec, RejectsFlagFieldsThatAreNotIntegers) {
    expect_rejected(with_field(5, "x"), TelemetryFault::NotANumber, "sgt_stat", "x");
    expect_rejected(with_field(6, "1.0"), TelemetryFault::NotANumber, "is_moving", "1.0");
}

TEST(TelemetryCodec, RejectsHeadingOutsideZeroTo360WithTheDocumentedMessage) {
    const auto r = rejection(with_field(8, "361.5"));
    EXPECT_EQ(r.fault, TelemetryFault::OutOfRange);
    EXPECT_EQ(r.field, "hdg");
    EXPECT_EQ(r.message, "field 8 (hdg) = '361.5': out of range, allowed [0, 360]");
    expect_rejected(with_field(8, "-0.01"), TelemetryFault::OutOfRange, "hdg", "-0.01");
    expect_rejected(with_field(8, "360.001"), TelemetryFault::OutOfRange, "hdg", "360.001");
}

TEST(TelemetryCodec, RejectsFlagsOtherThanZeroOrOne) {
    const std::vector<std::pair<std::size_t, std::string>> flags = {
        {5, "sgt_stat"}, {6, "is_moving"}, {9, "deviation_warn"}};
    for (const auto& [number, name] : flags) {
        for (const char* v : {"2", "-1", "10"}) {
            expect_rejected(with_field(number, v), TelemetryFault::OutOfRange, name, v);
        }
    }
}

TEST(TelemetryCodec, RejectsIntegersBeyondInt64) {
    expect_rejected(with_field(2, "9223372036854775808"), TelemetryFault::OutOfRange, "Xenc",
                    "9223372036854775808");
    expect_rejected(with_field(5, "99999999999999999999"), TelemetryFault::OutOfRange, "sgt_stat",
                    "99999999999999999999");
}

// Issue 9 item 12: an int64 extreme such as Xerr = INT64_MIN once reached
// std::llabs in MotorHealth (undefined); no firmware sends such values.
TEST(TelemetryCodec, RejectsIntegersBeyondTheRangesTheFirmwareProduces) {
    const std::vector<std::tuple<std::size_t, std::string, std::string>> cases = {
        {2, "Xenc", "2147483648"},
        {2, "Xenc", "-2147483649"},
        {3, "Xerr", "-9223372036854775808"},
        {3, "Xerr", "2147483648"},
        {4, "sgt_val", "65536"},
        {4, "sgt_val", "-65536"},
        {7, "control_status", "32768"},
        {7, "control_status", "-32769"},
        {12, "fan_pwm", "-1"},
        {12, "fan_pwm", "1000001"}};
    for (const auto& [number, name, text] : cases) {
        expect_rejected(with_field(number, text), TelemetryFault::OutOfRange, name, text);
    }
    const auto r = rejection(with_field(3, "-9223372036854775808"));
    EXPECT_NE(r.message.find("allowed a decimal integer in [-2147483648, 2147483647]"),
              std::string::npos)
        << r.message;
    EXPECT_NE(rejection(with_field(12, "-1")).message.find("[0, 1000000]"), std::string::npos);
}

TEST(TelemetryCodec, RejectsDecimalsBeyondDouble) {
    expect_rejected(with_field(10, "1e400"), TelemetryFault::OutOfRange, "humid", "1e400");
}

TEST(TelemetryCodec, RejectsNanAndInfinityInEveryKindOfField) {
    expect_rejected(with_field(8, "nan"), TelemetryFault::NotFinite, "hdg", "nan");
    expect_rejected(with_field(10, "inf"), TelemetryFault::NotFinite, "humid", "inf");
    expect_rejected(with_field(11, "-infinity"), TelemetryFault::NotFinite, "temp", "-infinity");
    expect_rejected(with_field(11, "NAN"), TelemetryFault::NotFinite, "temp", "NAN");
    expect_rejected(with_field(2, "inf"), TelemetryFault::NotFinite, "Xenc", "inf");
    expect_rejected(with_field(6, "nan"), TelemetryFault::NotFinite, "is_moving", "nan");
}

TEST(TelemetryCodec, ReportsTheFirstBadFieldInWireOrder) {
    auto fields = kGood;
    fields[2] = "x";    // Xerr
    fields[7] = "999";  // hdg
    EXPECT_EQ(rejection(join(fields)).field, "Xerr");
}

// Leading zeros keep a line valid while padding it to an exact length.
std::string padded_line(std::size_t length) {
    const std::string base = join(kGood);
    return with_field(2, std::string(length - base.size(), '0') + kGood[1]);
}

TEST(TelemetryCodec, AcceptsA256ByteLineAndRejectsA257ByteOne) {
    ASSERT_EQ(padded_line(256).size(), 256u);
    EXPECT_EQ(accept(padded_line(256)).Xenc, 1200);
    EXPECT_EQ(accept(padded_line(256) + "\r").Xenc, 1200);
    const auto r = rejection(padded_line(257));
    EXPECT_EQ(r.fault, TelemetryFault::TooLong);
    EXPECT_EQ(r.field, "line");
    EXPECT_NE(r.message.find("257 bytes"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("at most 256"), std::string::npos) << r.message;
}

TEST(TelemetryCodec, MessagesEscapeControlBytesAndStayShort) {
    const auto r = rejection(with_field(2, std::string("\x01\xff") + std::string(100, 'a')));
    EXPECT_EQ(r.fault, TelemetryFault::NotANumber);
    EXPECT_NE(r.message.find("'\\x01\\xffaaa"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("...'"), std::string::npos) << r.message;
    EXPECT_LT(r.message.size(), 160u);
}

MotorTelemetry sample() {
    return {.Xenc = -51200,
            .Xerr = 7,
            .sgt_val = 300,
            .sgt_stat = 1,
            .is_moving = 0,
            .control_status = 4,
            .hdg = 359.99,
            .deviation_warn = 1,
            .humid = 87.25,
            .temp = -4.5,
            .fan_pwm = 255};
}

TEST(TelemetryCodec, FormatsTheControllerLine) {
    EXPECT_EQ(format_telemetry(sample()), "$;-51200;7;300;1;0;4;359.99;1;87.25;-4.50;255");
    EXPECT_EQ(format_telemetry(MotorTelemetry{}), "$;0;0;0;0;0;0;0.00;0;0.00;0.00;0");
}

TEST(TelemetryCodec, FormatRoundsDecimalsToTwoPlaces) {
    auto t = sample();
    t.hdg = 123.456;
    t.humid = -0.001;  // rounds to zero: printed without a sign
    EXPECT_EQ(format_telemetry(t), "$;-51200;7;300;1;0;4;123.46;1;0.00;-4.50;255");
}

TEST(TelemetryCodec, FormatThenParseRoundTrips) {
    std::vector<MotorTelemetry> cases = {MotorTelemetry{}, sample()};
    auto extremes = sample();
    extremes.Xenc = INT32_MIN;
    extremes.Xerr = INT32_MAX;
    extremes.sgt_val = -65535;
    extremes.control_status = 32767;
    extremes.fan_pwm = 1000000;
    extremes.hdg = 360.0;
    extremes.humid = 100.0;
    extremes.temp = -273.15;
    cases.push_back(extremes);
    for (const auto& t : cases) {
        EXPECT_EQ(accept(format_telemetry(t)), t) << format_telemetry(t);
        EXPECT_EQ(format_telemetry(accept(format_telemetry(t))), format_telemetry(t));
    }
}

TEST(TelemetryCodec, FaultNamesAreDistinct) {
    EXPECT_STREQ(to_string(TelemetryFault::FieldCount), "field_count");
    EXPECT_STREQ(to_string(TelemetryFault::TooLong), "too_long");
    EXPECT_STRNE(to_string(TelemetryFault::NotANumber), to_string(TelemetryFault::NotFinite));
}

}  // namespace
}  // namespace fg
