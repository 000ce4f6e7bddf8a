#pragma once
// fg-soak: every image on disk against every CamEvent the subscriber received. Pure.
//
// Delivery is at least once (docs/mqtt-api.md), so an id may arrive twice; what must
// hold is: every CamEvent names a file that was saved, and every saved file has its
// CamEvent except exactly the ones the daemon counted as dropped (outbox full,
// Status `counters.events_dropped`, summed over the daemon's lifetimes).
//
// The soak deletes images itself: announced ones when the tmpfs is half full (as a
// station that fetched them would) and the whole root in the root_deleted fault,
// announced or not. A deleted image is still a saved file here: deleting it took its
// bytes, not its CamEvent, which the daemon's outbox still owes (in memory, and in the
// journal it writes again). So no deletion excuses a missing CamEvent; the deletions are
// only counted, and an image the soak says it deleted but never listed as saved is a
// bug of the soak's ledger, which fails too.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace fg::soak {

/// The images the soak deleted on purpose, as ids; each must also be a saved file.
struct SoakDeletions {
    std::set<std::string> pruned;     ///< announced, deleted as fetched by the station
    std::set<std::string> with_root;  ///< deleted with the root (root_deleted)
    /// Of with_root: those whose CamEvent had not arrived yet when deleted (the case that
    /// proves the outbox still delivers what it owes for a file that is gone).
    std::set<std::string> unannounced_when_deleted;
};

struct Reconciliation {
    std::size_t events_received = 0;               ///< CamEvents, duplicates included
    std::size_t events_unique = 0;                 ///< distinct ids
    std::size_t files = 0;                         ///< images saved (seen on disk)
    std::uint64_t counted_drops = 0;               ///< CamEvents the daemon said it dropped
    std::size_t deleted_pruned = 0;                ///< of the files: deleted as fetched
    std::size_t deleted_with_root = 0;             ///< of the files: deleted with the root
    std::size_t deleted_unannounced = 0;           ///< of those: deleted before their CamEvent came
    std::vector<std::string> files_without_event;  ///< ids, sorted
    std::vector<std::string> events_without_file;  ///< ids, sorted
    bool ok = false;
    std::string verdict;  ///< one line: why it holds or what is wrong
};

/// `event_ids`: every CamEvent id received (`<tower>/<camera>/<ms>.jxl`), in any order;
/// `file_ids`: the id of every image saved (the same form), the deleted ones included.
Reconciliation reconcile(const std::vector<std::string>& event_ids,
                         const std::set<std::string>& file_ids, std::uint64_t counted_drops,
                         const SoakDeletions& deleted = {});

}  // namespace fg::soak
