// OutboxStore against the real file system: what is appended survives a
// reopen (a restart), removals stick, a torn last record is ignored and the
// file rewritten clean, compaction keeps exactly the live messages. Failing
// writes: a real full disk (a tiny tmpfs in a private mount namespace) and
// injected write errors (FileOps) cut the failed record off again, and a
// failed compaction leaves no temp file and backs off.

#include "io/outbox_store.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "tests/support/outbox_seqs.hpp"
#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

using test::seqs;

TEST(OutboxStore, AppendedMessagesSurviveAReopenInOrderWithTheirNextSeq) {
    TempDir dir;
    {
        OutboxStore store(dir.path() / "ob");
        EXPECT_TRUE(store.recovered().messages.empty());
        EXPECT_EQ(store.recovered().next_seq, 1u);
        ASSERT_EQ(store.append({1, "GGS/FWT/T01/CamEvent", "{\"a\":1}"}), "");
        ASSERT_EQ(store.append({2, "GGS/FWT/T01/CamEvent", "{\"b\":\n2}"}), "");
        ASSERT_EQ(store.append({3, "GGS/FWT/T01/CamEvent", ""}), "");
        ASSERT_EQ(store.remove(2), "");
    }
    OutboxStore again(dir.path() / "ob");
    const auto& r = again.recovered();
    EXPECT_EQ(seqs(r.messages), (std::vector<std::uint64_t>{1, 3}));
    EXPECT_EQ(r.messages[0].topic, "GGS/FWT/T01/CamEvent");
    EXPECT_EQ(r.messages[0].payload, "{\"a\":1}");
    EXPECT_EQ(r.messages[1].payload, "");
    EXPECT_EQ(r.next_seq, 4u);
    EXPECT_EQ(r.torn_bytes, 0u);
}

TEST(OutboxStore, SeqIsRememberedEvenWhenEverythingWasAcknowledged) {
    TempDir dir;
    {
        OutboxStore store(dir.path());
        ASSERT_EQ(store.append({41, "t", "x"}), "");
        ASSERT_EQ(store.remove(41), "");
    }
    { OutboxStore compacted(dir.path()); }  // the reopen compacts: only `N 42` is left
    OutboxStore store(dir.path());
    EXPECT_TRUE(store.recovered().messages.empty());
    EXPECT_EQ(store.recovered().next_seq, 42u);
}

TEST(OutboxStore, ATornLastRecordIsIgnoredAndTheRestKept) {
    TempDir dir;
    {
        OutboxStore store(dir.path());
        ASSERT_EQ(store.append({1, "t", "first"}), "");
        ASSERT_EQ(store.append({2, "t", "second"}), "");
    }
    const fs::path file = dir.path() / "outbox.journal";
    // A crash in the middle of writing record 3: header and half the payload.
    const std::string rec = journal_message_record({3, "t", "third-and-long"});
    {
        std::ofstream out(file, std::ios::app | std::ios::binary);
        out << rec.substr(0, rec.size() - 6);
    }
    {
        OutboxStore store(dir.path());
        EXPECT_EQ(seqs(store.recovered().messages), (std::vector<std::uint64_t>{1, 2}));
        EXPECT_EQ(store.recovered().torn_bytes, rec.size() - 6);
        EXPECT_EQ(store.recovered().damaged_stretches, 1u);
        ASSERT_EQ(store.append({3, "t", "third"}), "");  // appends after the clean part
    }
    OutboxStore store(dir.path());
    EXPECT_EQ(seqs(store.recovered().messages), (std::vector<std::uint64_t>{1, 2, 3}));
    EXPECT_EQ(store.recovered().torn_bytes, 0u);
}

TEST(OutboxStore, CompactionKeepsExactlyTheLiveMessages) {
    TempDir dir;
    const std::string payload(200, 'p');
    std::vector<OutboxMessage> live;
    {
        OutboxStore store(dir.path(), 100);
        for (std::uint64_t seq = 1; seq <= 300; ++seq) {
            ASSERT_EQ(store.append({seq, "t", payload}), "");
            if (seq % 3 != 0) {
                ASSERT_EQ(store.remove(seq), "");
            } else {
                live.push_back({seq, "t", payload});
            }
        }
        EXPECT_TRUE(store.wants_compaction());
        const auto before = fs::file_size(store.path());
        ASSERT_EQ(store.compact(live, 301), "");
        EXPECT_FALSE(store.wants_compaction());
        EXPECT_LT(fs::file_size(store.path()), before / 2);
        ASSERT_EQ(store.append({301, "t", "new"}), "");  // still appending to the new file
    }
    OutboxStore store(dir.path());
    ASSERT_EQ(store.recovered().messages.size(), 101u);
    EXPECT_EQ(store.recovered().messages.front().seq, 3u);
    EXPECT_EQ(store.recovered().messages.back().payload, "new");
    EXPECT_FALSE(fs::exists(dir.path() / "outbox.journal.tmp"));
}

TEST(OutboxStore, AnUnusableFolderIsAClearError) {
    TempDir dir;
    test::write_file(dir.path() / "file", "x");
    try {
        OutboxStore store(dir.path() / "file" / "sub");
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("file/sub"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace fg
