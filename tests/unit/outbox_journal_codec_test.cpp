// The outbox journal record format (core/outbox_journal_codec.hpp): the
// documented text, a journal written before the move to boost::crc_32_type,
// and damage: a failed append in the middle, a torn end, a flipped bit and
// lengths that would wrap are skipped and counted, never thrown.

#include "core/outbox_journal_codec.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

namespace fg {
namespace {

std::vector<std::uint64_t> seqs(const JournalContents& r) {
    std::vector<std::uint64_t> out;
    for (const auto& m : r.messages)
        out.push_back(m.seq);
    return out;
}

std::string rec(std::uint64_t seq, const std::string& payload) {
    return journal_message_record({seq, "GGS/FWT/T01/CamEvent", payload});
}

TEST(OutboxJournalCodec, TheChecksumIsTheStandardCrc32) {
    EXPECT_EQ(journal_crc32("1234", "56789"), 0xCBF43926u);  // the CRC-32 check value
    EXPECT_EQ(journal_crc32("", ""), 0u);
}

TEST(OutboxJournalCodec, RecordsAreTheDocumentedText) {
    EXPECT_EQ(journal_message_record({7, "t", "123456789"}).substr(0, 8), "A 7 1 9 ");
    EXPECT_EQ(journal_message_record({1, "1234", "56789"}), "A 1 4 5 cbf43926\n123456789\n");
    EXPECT_EQ(journal_next_seq_record(42), "N 42\n");
    EXPECT_EQ(journal_removal_record(3), "D 3\n");
    EXPECT_EQ(journal_announced_record("RGB", 1765572000123), "M 1765572000123 RGB\n");
}

TEST(OutboxJournalCodec, AJournalWrittenBeforeTheBoostCrcStillParses) {
    std::ifstream in(
        std::string(FG_SOURCE_DIR) + "/tests/data/outbox_journal_before_boost_crc.journal",
        std::ios::binary);
    ASSERT_TRUE(in);
    std::ostringstream text;
    text << in.rdbuf();
    const JournalContents r = parse_outbox_journal(text.str());
    EXPECT_EQ(seqs(r), (std::vector<std::uint64_t>{1, 3, 4, 5}));  // 2 was removed
    EXPECT_EQ(r.next_seq, 6u);
    EXPECT_EQ(r.damaged_stretches, 0u);
    EXPECT_EQ(r.messages[0].topic, "GGS/FWT/T01/CamEvent");
    EXPECT_NE(r.messages[0].payload.find("\"file\":\"RGB/1765572000121.jxl\""), std::string::npos);
    EXPECT_EQ(r.messages[3].payload, std::string("binary\0\xff\n end", 14));
}

TEST(OutboxJournalCodec, RecordsAfterAPartialAppendAreKeptAndTheDamageCounted) {
    // What a failed write used to leave: half a record, then later appends behind it.
    const std::string partial = rec(2, "{\"second\":2}").substr(0, 30);
    const std::string text = rec(1, "{\"first\":1}") + partial + journal_removal_record(1) +
                             rec(3, "{\"third\":3}") + rec(4, "{\"fourth\":4}");
    const JournalContents r = parse_outbox_journal(text);
    // The removal of 1 sat in the damaged stretch: 1 is sent again (stations drop it by id).
    EXPECT_EQ(seqs(r), (std::vector<std::uint64_t>{1, 3, 4}));
    EXPECT_EQ(r.damaged_stretches, 1u);
    EXPECT_EQ(r.damaged_bytes, partial.size() + journal_removal_record(1).size());
    EXPECT_EQ(r.torn_bytes, 0u);
    EXPECT_EQ(r.next_seq, 5u);
}

TEST(OutboxJournalCodec, ACorruptedPayloadFailsItsChecksumAndOnlyThatRecordIsSkipped) {
    std::string bad = rec(2, "flip");
    bad[bad.size() - 2] = 'X';
    const JournalContents r = parse_outbox_journal(rec(1, "good") + bad + rec(3, "after"));
    EXPECT_EQ(seqs(r), (std::vector<std::uint64_t>{1, 3}));
    EXPECT_EQ(r.damaged_stretches, 1u);
    EXPECT_EQ(r.damaged_bytes, bad.size());
}

TEST(OutboxJournalCodec, ATornLastRecordIsCountedAsTornBytes) {
    const std::string torn = rec(2, "second-and-long").substr(0, 35);
    const JournalContents r = parse_outbox_journal(rec(1, "first") + torn);
    EXPECT_EQ(seqs(r), std::vector<std::uint64_t>{1});
    EXPECT_EQ(r.torn_bytes, torn.size());
    EXPECT_EQ(r.damaged_bytes, torn.size());
    EXPECT_EQ(r.damaged_stretches, 1u);
}

TEST(OutboxJournalCodec, LengthsThatWouldWrapPastTheEndAreDamageNotACrash) {
    const std::string max = std::to_string(std::numeric_limits<std::size_t>::max());
    for (const std::string& header : std::vector<std::string>{
             "A 1 " + max + " 2 00000000\n", "A 1 2 " + max + " 00000000\n",
             "A 1 " + max + " " + max + " 00000000\n", "A 1 99999999999999999999 1 0\n",
             // 2^63 + 2^63 + 1 == 1: the old check passed, substr threw
             "A 1 9223372036854775808 9223372036854775808 0\n"}) {
        const JournalContents r = parse_outbox_journal(header + "\nab\n" + rec(2, "after"));
        EXPECT_EQ(seqs(r), std::vector<std::uint64_t>{2}) << header;
        EXPECT_EQ(r.damaged_stretches, 1u) << header;
    }
    EXPECT_TRUE(parse_outbox_journal("Z\nA").messages.empty());
    EXPECT_EQ(parse_outbox_journal("Z\nA").torn_bytes, 3u);
}

TEST(OutboxJournalCodec, AnnouncedRecordsKeepTheNewestTimestampPerCamera) {
    const JournalContents r = parse_outbox_journal(
        journal_announced_record("RGB", 200) + journal_announced_record("NIR", 50) +
        journal_announced_record("RGB", 100) + journal_announced_record("My Cam", 7));
    EXPECT_EQ(r.announced,
              (std::map<std::string, UnixMs>{{"My Cam", 7}, {"NIR", 50}, {"RGB", 200}}));
    EXPECT_EQ(r.damaged_stretches, 0u);
}

TEST(OutboxJournalCodec, ACameraNameThatCannotBeStoredGivesNoRecord) {
    EXPECT_EQ(journal_announced_record("", 1), "");
    EXPECT_EQ(journal_announced_record("a\nb", 1), "");
    EXPECT_EQ(journal_announced_record(std::string(300, 'c'), 1), "");
    // ... and such a record is damage when read, so what is read can always be written.
    EXPECT_TRUE(parse_outbox_journal("M 1 " + std::string(300, 'c') + "\n").announced.empty());
}

}  // namespace
}  // namespace fg
