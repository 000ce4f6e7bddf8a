// libFuzzer target for the outbox journal parser: whatever is on disk at
// start-up (a torn append, a failed write, a flipped bit, garbage) goes
// through parse_outbox_journal before anything else runs, so it must never
// throw, crash or wrap a length.
//
// Invariants (any violation aborts, which libFuzzer reports as a crash):
// - the damage accounting fits the input: torn_bytes <= damaged_bytes <= size,
//   and no damage is reported without a damaged stretch;
// - sequence numbers are unique and increasing, and next_seq is past every one;
// - the recovered messages, written out again, parse back to the same
//   messages with no damage (what the daemon rewrites at start-up is clean).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/outbox_journal_codec.hpp"

namespace {

void check(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "invariant broken: %s\n", what);
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const fg::JournalContents r = fg::parse_outbox_journal(text);
    check(r.torn_bytes <= r.damaged_bytes && r.damaged_bytes <= size, "damage larger than input");
    check((r.damaged_bytes == 0) == (r.damaged_stretches == 0), "damage without a stretch");
    std::string clean = fg::journal_next_seq_record(r.next_seq);
    for (const auto& [camera, ms] : r.announced)
        clean += fg::journal_announced_record(camera, ms);
    std::uint64_t last = 0;
    for (const auto& m : r.messages) {
        check(m.seq > last || (last == 0 && m.seq == 0), "seqs not increasing");
        check(r.next_seq > m.seq || m.seq == UINT64_MAX, "next_seq not past a message");
        last = m.seq;
        clean += fg::journal_message_record(m);
    }
    const fg::JournalContents again = fg::parse_outbox_journal(clean);
    check(again.damaged_stretches == 0, "rewritten journal reads as damaged");
    check(again.messages.size() == r.messages.size(), "rewrite lost or added messages");
    for (std::size_t i = 0; i < r.messages.size(); ++i) {
        check(again.messages[i].seq == r.messages[i].seq &&
                  again.messages[i].topic == r.messages[i].topic &&
                  again.messages[i].payload == r.messages[i].payload,
              "rewrite changed a message");
    }
    check(again.announced == r.announced, "rewrite changed a watermark");
    return 0;
}
