// Outbox: order, in-flight window, resend after loss or failure, drop-oldest counted.

#include "core/outbox.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace fg {
namespace {

/// Takes every message the window allows; returns their payloads in order.
std::vector<std::string> take_all(Outbox& box) {
    std::vector<std::string> out;
    while (auto m = box.take_next())
        out.push_back(m->payload);
    return out;
}

using Payloads = std::vector<std::string>;

TEST(Outbox, SendsInPushOrderWithIncreasingSeq) {
    Outbox box(10, 10);
    const auto s1 = box.push("t", "a");
    const auto s2 = box.push("t", "b");
    const auto s3 = box.push("u", "c");
    EXPECT_LT(s1, s2);
    EXPECT_LT(s2, s3);
    auto m = box.take_next();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->seq, s1);
    EXPECT_EQ(m->topic, "t");
    EXPECT_EQ(m->payload, "a");
    EXPECT_EQ(take_all(box), (Payloads{"b", "c"}));
    EXPECT_EQ(box.size(), 3u);
    EXPECT_EQ(box.in_flight(), 3u);
}

TEST(Outbox, EmptyGivesNothing) {
    Outbox box(10, 10);
    EXPECT_FALSE(box.take_next());
    EXPECT_EQ(box.size(), 0u);
}

TEST(Outbox, WindowLimitsInFlightAndAckOpensIt) {
    Outbox box(10, 2);
    const auto s1 = box.push("t", "a");
    box.push("t", "b");
    box.push("t", "c");
    EXPECT_EQ(take_all(box), (Payloads{"a", "b"}));
    EXPECT_EQ(box.in_flight(), 2u);
    EXPECT_FALSE(box.take_next());
    box.acknowledge(s1);
    EXPECT_EQ(box.size(), 2u);
    EXPECT_EQ(box.in_flight(), 1u);
    EXPECT_EQ(take_all(box), (Payloads{"c"}));
}

TEST(Outbox, AcknowledgedMessagesAreForgotten) {
    Outbox box(10, 10);
    const auto s1 = box.push("t", "a");
    const auto s2 = box.push("t", "b");
    take_all(box);
    box.acknowledge(s2);  // out of order is fine
    box.acknowledge(s1);
    EXPECT_EQ(box.size(), 0u);
    box.connection_lost();
    EXPECT_FALSE(box.take_next());
}

TEST(Outbox, UnknownAckAndRetryAreIgnored) {
    Outbox box(10, 10);
    const auto s1 = box.push("t", "a");
    box.acknowledge(s1 + 100);
    box.retry(s1 + 100);
    EXPECT_EQ(box.size(), 1u);
    box.acknowledge(s1);
    box.acknowledge(s1);  // a duplicate ack
    EXPECT_EQ(box.size(), 0u);
}

TEST(Outbox, ConnectionLostResendsInFlightFirstInOriginalOrder) {
    Outbox box(10, 2);
    box.push("t", "a");
    box.push("t", "b");
    box.push("t", "c");
    EXPECT_EQ(take_all(box), (Payloads{"a", "b"}));
    box.connection_lost();
    EXPECT_EQ(box.in_flight(), 0u);
    EXPECT_EQ(box.size(), 3u);
    EXPECT_EQ(take_all(box), (Payloads{"a", "b"}));
}

TEST(Outbox, RetryPutsMessageBeforeQueuedOnes) {
    Outbox box(10, 3);
    box.push("t", "a");
    const auto s2 = box.push("t", "b");
    box.push("t", "c");
    box.push("t", "d");
    EXPECT_EQ(take_all(box), (Payloads{"a", "b", "c"}));
    box.retry(s2);
    EXPECT_EQ(box.in_flight(), 2u);
    EXPECT_EQ(take_all(box), (Payloads{"b"}));
}

TEST(Outbox, SeveralFailedMessagesAreResentInPushOrderWhicheverFailedFirst) {
    Outbox box(10, 3);
    const auto s1 = box.push("t", "a");
    const auto s2 = box.push("t", "b");
    const auto s3 = box.push("t", "c");
    box.push("t", "d");
    EXPECT_EQ(take_all(box), (Payloads{"a", "b", "c"}));
    box.retry(s1);  // the link reports its failures oldest first ...
    box.retry(s2);
    EXPECT_EQ(take_all(box), (Payloads{"a", "b"}));
    box.retry(s2);  // ... or newest first
    box.retry(s1);
    box.retry(s3);
    EXPECT_EQ(take_all(box), (Payloads{"a", "b", "c"}));
}

TEST(Outbox, ConnectionLostAfterRetryKeepsPushOrder) {
    Outbox box(10, 3);
    box.push("t", "a");
    const auto s2 = box.push("t", "b");
    box.push("t", "c");
    take_all(box);
    box.retry(s2);
    box.connection_lost();
    EXPECT_EQ(take_all(box), (Payloads{"a", "b", "c"}));
}

TEST(Outbox, RetryOfQueuedMessageChangesNothing) {
    Outbox box(10, 1);
    box.push("t", "a");
    const auto s2 = box.push("t", "b");
    box.take_next();
    box.retry(s2);  // not in flight
    EXPECT_EQ(box.in_flight(), 1u);
    EXPECT_FALSE(box.take_next());
}

TEST(Outbox, FullDropsOldestAndCounts) {
    Outbox box(3, 10);
    for (const char* p : {"a", "b", "c", "d", "e"})
        box.push("t", p);
    EXPECT_EQ(box.size(), 3u);
    EXPECT_EQ(box.dropped(), 2u);
    EXPECT_EQ(take_all(box), (Payloads{"c", "d", "e"}));
}

TEST(Outbox, InFlightMessageDroppedForSpaceIsNeverResent) {
    Outbox box(2, 10);
    const auto s1 = box.push("t", "a");
    box.push("t", "b");
    take_all(box);
    box.push("t", "c");  // drops "a", which is in flight
    EXPECT_EQ(box.dropped(), 1u);
    EXPECT_EQ(box.in_flight(), 1u);
    box.retry(s1);        // its late failure is unknown now
    box.acknowledge(s1);  // and so is its late ack
    EXPECT_EQ(box.size(), 2u);
    box.connection_lost();
    EXPECT_EQ(take_all(box), (Payloads{"b", "c"}));
}

TEST(Outbox, LateAckForRequeuedMessageRemovesIt) {
    Outbox box(10, 10);
    const auto s1 = box.push("t", "a");
    box.push("t", "b");
    take_all(box);
    box.connection_lost();
    box.acknowledge(s1);  // the broker had it after all
    EXPECT_EQ(take_all(box), (Payloads{"b"}));
}

TEST(Outbox, ZeroLimitsAreRejected) {
    EXPECT_THROW(Outbox(0, 1), std::invalid_argument);
    EXPECT_THROW(Outbox(1, 0), std::invalid_argument);
}

TEST(Outbox, LargeBacklogDrainsWithWindow) {
    Outbox box(20000, 1000);
    for (int i = 0; i < 20000; ++i)
        box.push("t", std::to_string(i));
    std::uint64_t expected = 1;
    int acked = 0;
    while (auto m = box.take_next()) {
        EXPECT_EQ(m->seq, expected++);
        box.acknowledge(m->seq);
        ++acked;
    }
    EXPECT_EQ(acked, 20000);
    EXPECT_EQ(box.size(), 0u);
}

TEST(OutboxBytes, DropsTheOldestToStayUnderTheByteBoundAndReportsThem) {
    Outbox box(100, 10, 10);
    const auto s1 = box.push("t", "aaaa");
    const auto s2 = box.push("t", "bbbb");
    EXPECT_EQ(box.bytes(), 8u);
    const auto s3 = box.push("t", "cccc");  // 12 > 10: the oldest goes
    EXPECT_EQ(box.size(), 2u);
    EXPECT_EQ(box.bytes(), 8u);
    EXPECT_EQ(box.dropped(), 1u);
    EXPECT_EQ(box.take_evicted(), std::vector<std::uint64_t>{s1});
    EXPECT_TRUE(box.take_evicted().empty());  // handed over once
    EXPECT_EQ(take_all(box), (Payloads{"bbbb", "cccc"}));
    EXPECT_TRUE(box.acknowledge(s2));
    EXPECT_FALSE(box.acknowledge(s2));
    EXPECT_EQ(box.bytes(), 4u);
    (void)s3;
}

TEST(OutboxBytes, AMessageBiggerThanTheBoundIsKeptAlone) {
    Outbox box(100, 10, 4);
    box.push("t", "ab");
    box.push("t", "0123456789");
    EXPECT_EQ(box.size(), 1u);
    EXPECT_EQ(box.dropped(), 1u);
    EXPECT_EQ(take_all(box), (Payloads{"0123456789"}));
}

TEST(OutboxBytes, CountBoundAlsoReportsEvicted) {
    Outbox box(2, 10);
    const auto s1 = box.push("t", "a");
    box.push("t", "b");
    box.push("t", "c");
    EXPECT_EQ(box.take_evicted(), std::vector<std::uint64_t>{s1});
}

TEST(OutboxRestore, KeepsRecoveredSeqsAndContinuesAfterThem) {
    Outbox box(10, 10);
    box.restore(OutboxMessage{7, "t", "x"});
    box.restore(OutboxMessage{9, "t", "y"});
    EXPECT_EQ(box.next_seq(), 10u);
    box.set_next_seq(5);  // never lowered
    EXPECT_EQ(box.next_seq(), 10u);
    box.set_next_seq(42);
    EXPECT_EQ(box.push("t", "z"), 42u);
    EXPECT_EQ(take_all(box), (Payloads{"x", "y", "z"}));
    EXPECT_THROW(box.restore(OutboxMessage{3, "t", "old"}), std::invalid_argument);
}

TEST(OutboxRestore, BoundsApplyToRecoveredMessages) {
    Outbox box(2, 10);
    for (std::uint64_t seq = 1; seq <= 5; ++seq)
        box.restore(OutboxMessage{seq, "t", std::to_string(seq)});
    EXPECT_EQ(box.size(), 2u);
    EXPECT_EQ(box.dropped(), 3u);
    EXPECT_EQ(box.take_evicted(), (std::vector<std::uint64_t>{1, 2, 3}));
    const auto snap = box.snapshot();
    ASSERT_EQ(snap.size(), 2u);
    EXPECT_EQ(snap[0].seq, 4u);
    EXPECT_EQ(snap[1].payload, "5");
}

TEST(OutboxRestore, ZeroByteBoundIsRefused) {
    EXPECT_THROW(Outbox(1, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace fg
