#pragma once
// fg-soak: every image on disk against every CamEvent the subscriber received. Pure.
//
// Delivery is at least once (docs/mqtt-api.md), so an id may arrive twice; what must
// hold is: every CamEvent names a file that was saved, and every saved file has its
// CamEvent except exactly the ones the daemon counted as dropped (outbox full,
// Status `counters.events_dropped`, summed over the daemon's lifetimes).

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace fg::soak {

struct Reconciliation {
    std::size_t events_received = 0;               ///< CamEvents, duplicates included
    std::size_t events_unique = 0;                 ///< distinct ids
    std::size_t files = 0;                         ///< images saved (seen on disk)
    std::uint64_t counted_drops = 0;               ///< CamEvents the daemon said it dropped
    std::vector<std::string> files_without_event;  ///< ids, sorted
    std::vector<std::string> events_without_file;  ///< ids, sorted
    bool ok = false;
    std::string verdict;  ///< one line: why it holds or what is wrong
};

/// `event_ids`: every CamEvent id received (`<tower>/<camera>/<ms>.jxl`), in any order;
/// `file_ids`: the id of every image saved (the same form).
Reconciliation reconcile(const std::vector<std::string>& event_ids,
                         const std::set<std::string>& file_ids, std::uint64_t counted_drops);

}  // namespace fg::soak
