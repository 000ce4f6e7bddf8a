// Motor commands: encoding of p / kd<heading> / raw lines, and the homing sequence.
#include "core/motor_command.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace fg {
namespace {

std::string kd(double heading) {
    return encode_command(cmd::DriveTo{heading});
}

TEST(MotorCommand, StopIsP) {
    EXPECT_EQ(encode_command(cmd::Stop{}), "p");
}

TEST(MotorCommand, DriveToPrintsAtMostTwoDecimalsWithoutTrailingZeros) {
    EXPECT_EQ(kd(123.4), "kd123.4");
    EXPECT_EQ(kd(0.0), "kd0");
    EXPECT_EQ(kd(359.99), "kd359.99");
    EXPECT_EQ(kd(90.0), "kd90");
    EXPECT_EQ(kd(12.5), "kd12.5");
    EXPECT_EQ(kd(12.345678), "kd12.35");
    EXPECT_EQ(kd(0.004), "kd0");
}

TEST(MotorCommand, DriveToNormalisesTheHeadingIntoZeroTo360) {
    EXPECT_EQ(kd(360.0), "kd0");
    EXPECT_EQ(kd(370.5), "kd10.5");
    EXPECT_EQ(kd(-10.0), "kd350");
    EXPECT_EQ(kd(-360.0), "kd0");
    EXPECT_EQ(kd(-0.0), "kd0");
    EXPECT_EQ(kd(720.25), "kd0.25");
    EXPECT_EQ(kd(359.999), "kd0");  // rounds to 360.00, which is 0
    EXPECT_EQ(kd(-0.001), "kd0");
}

TEST(MotorCommand, DriveToRejectsNonFiniteHeadings) {
    EXPECT_THROW(kd(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
    EXPECT_THROW(kd(std::numeric_limits<double>::infinity()), std::invalid_argument);
    EXPECT_THROW(kd(-std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(MotorCommand, RawIsSentVerbatim) {
    EXPECT_EQ(encode_command(cmd::Raw{"ud56"}), "ud56");
    EXPECT_EQ(encode_command(cmd::Raw{"kd 12; x"}), "kd 12; x");
}

TEST(MotorCommand, RawRejectsLineBreaksAndNonPrintableBytes) {
    for (const std::string& bad :
         {std::string("p\n"), std::string("p\rkd0"), std::string("a\tb"), std::string("\x7f"),
          std::string("\xc3\xa9"), std::string("a\0b", 3), std::string()}) {
        EXPECT_THROW(encode_command(cmd::Raw{bad}), std::invalid_argument) << bad;
    }
}

TEST(MotorCommand, RawErrorNamesTheOffendingByte) {
    try {
        encode_command(cmd::Raw{"ab\ncd"});
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("byte 10 at offset 2"), std::string::npos) << e.what();
    }
}

TEST(MotorCommand, HomingSequenceIsREQWaitYUd56) {
    const auto steps = homing_sequence();
    ASSERT_EQ(steps.size(), 5u);
    const char* lines[] = {"r", "e", "q", "y", "ud56"};
    for (std::size_t i = 0; i < steps.size(); ++i) {
        EXPECT_EQ(steps[i].line, lines[i]);
        EXPECT_EQ(steps[i].wait_after, i == 2) << steps[i].line;
        EXPECT_NO_THROW(encode_command(cmd::Raw{steps[i].line}));
    }
    EXPECT_EQ(kHomingWait, std::chrono::seconds(60));
}

}  // namespace
}  // namespace fg
