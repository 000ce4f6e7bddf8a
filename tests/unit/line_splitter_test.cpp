// LineSplitter: LF and CRLF, lines split across feeds, overlong lines dropped whole.
#include "core/line_splitter.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace fg {
namespace {

using Lines = std::vector<std::string>;

// Feeds one byte at a time, the way a slow serial port may deliver.
Lines feed_bytewise(LineSplitter& s, std::string_view bytes) {
    Lines out;
    for (char c : bytes) {
        for (auto& l : s.feed(std::string_view(&c, 1)))
            out.push_back(std::move(l));
    }
    return out;
}

TEST(LineSplitter, SplitsLfAndCrlfLines) {
    LineSplitter s;
    EXPECT_EQ(s.feed("a;1\nb;2\r\nc;3\n"), (Lines{"a;1", "b;2", "c;3"}));
    EXPECT_EQ(s.pending_bytes(), 0u);
}

TEST(LineSplitter, HoldsAnUnterminatedLineUntilItsNewline) {
    LineSplitter s;
    EXPECT_TRUE(s.feed("$;12").empty());
    EXPECT_TRUE(s.feed("00;-3").empty());
    EXPECT_EQ(s.feed(";7\r"), Lines{});
    EXPECT_EQ(s.feed("\nnext"), Lines{"$;1200;-3;7"});
    EXPECT_EQ(s.pending_bytes(), 4u);
}

TEST(LineSplitter, ByteByByteGivesTheSameLinesAsOneRead) {
    const std::string stream = "$;1;2\r\n\r\n$;3;4\n\n$;5;6\r\n";
    LineSplitter whole;
    LineSplitter bytewise;
    const Lines expected{"$;1;2", "$;3;4", "$;5;6"};
    EXPECT_EQ(whole.feed(stream), expected);
    EXPECT_EQ(feed_bytewise(bytewise, stream), expected);
}

TEST(LineSplitter, SkipsEmptyLines) {
    LineSplitter s;
    EXPECT_EQ(s.feed("\n\r\n\n\nx\n\r\n"), Lines{"x"});
}

TEST(LineSplitter, KeepsALoneCarriageReturnInsideALineAsData) {
    LineSplitter s;
    EXPECT_EQ(s.feed("a\rb\n"), Lines{"a\rb"});
}

TEST(LineSplitter, AcceptsALineOfExactlyMaxLineWithLfOrCrlf) {
    LineSplitter s(8);
    EXPECT_EQ(s.feed("12345678\n"), Lines{"12345678"});
    EXPECT_EQ(feed_bytewise(s, "12345678\r\n"), Lines{"12345678"});
    EXPECT_EQ(s.overlong_dropped(), 0u);
}

TEST(LineSplitter, DropsAnOverlongLineWholeAndCountsIt) {
    LineSplitter s(8);
    EXPECT_EQ(s.feed("ok\n123456789\nafter\n"), (Lines{"ok", "after"}));
    EXPECT_EQ(s.overlong_dropped(), 1u);
    EXPECT_EQ(s.feed("12345678x\r\n"), Lines{});  // 9 bytes + CRLF
    EXPECT_EQ(s.overlong_dropped(), 2u);
}

TEST(LineSplitter, DropsAnOverlongLineSplitAcrossFeedsUpToItsTerminator) {
    LineSplitter s(8);
    EXPECT_TRUE(s.feed("1234567").empty());
    EXPECT_TRUE(s.feed("89abc").empty());
    EXPECT_EQ(s.overlong_dropped(), 1u);
    EXPECT_TRUE(s.feed("tail of the same line").empty());
    EXPECT_EQ(s.feed("still\nnext\n"), Lines{"next"});
    EXPECT_EQ(s.overlong_dropped(), 1u);
}

TEST(LineSplitter, NeverBuffersMoreThanMaxLinePlusOne) {
    LineSplitter s(16);
    const std::string noise(10000, 'z');
    for (int i = 0; i < 50; ++i) {
        EXPECT_TRUE(s.feed(noise).empty());
        EXPECT_LE(s.pending_bytes(), 17u);
    }
    EXPECT_EQ(s.overlong_dropped(), 1u);
    EXPECT_EQ(s.feed("\nline\n"), Lines{"line"});
}

TEST(LineSplitter, CountsEachOverlongLineOnceWhenFedBytewise) {
    LineSplitter s(4);
    EXPECT_EQ(feed_bytewise(s, "aaaaaaaa\nbb\ncccccc\r\ndd\n"), (Lines{"bb", "dd"}));
    EXPECT_EQ(s.overlong_dropped(), 2u);
}

TEST(LineSplitter, RejectsZeroMaxLine) {
    EXPECT_THROW(LineSplitter(0), std::invalid_argument);
}

}  // namespace
}  // namespace fg
