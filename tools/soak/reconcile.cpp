#include "tools/soak/reconcile.hpp"

#include <algorithm>
#include <iterator>

namespace fg::soak {

namespace {

std::vector<std::string> minus(const std::set<std::string>& a, const std::set<std::string>& b) {
    std::vector<std::string> out;
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

// The first deleted id the ledger never listed as saved, or empty.
std::string unlisted_deletion(const SoakDeletions& d, const std::set<std::string>& files) {
    for (const auto* set : {&d.pruned, &d.with_root, &d.unannounced_when_deleted})
        if (const auto stray = minus(*set, files); !stray.empty()) return stray.front();
    return {};
}

}  // namespace

Reconciliation reconcile(const std::vector<std::string>& event_ids,
                         const std::set<std::string>& file_ids, std::uint64_t counted_drops,
                         const SoakDeletions& deleted) {
    Reconciliation r;
    const std::set<std::string> unique(event_ids.begin(), event_ids.end());
    r.events_received = event_ids.size();
    r.events_unique = unique.size();
    r.files = file_ids.size();
    r.counted_drops = counted_drops;
    r.deleted_pruned = deleted.pruned.size();
    r.deleted_with_root = deleted.with_root.size();
    r.deleted_unannounced = deleted.unannounced_when_deleted.size();
    r.files_without_event = minus(file_ids, unique);
    r.events_without_file = minus(unique, file_ids);
    std::string counts = std::to_string(r.events_unique) + " CamEvents, " +
                         std::to_string(r.files) + " files, " + std::to_string(counted_drops) +
                         " counted drops";
    if (r.deleted_pruned + r.deleted_with_root > 0)
        counts += " (of the files, deleted by the soak: " + std::to_string(r.deleted_pruned) +
                  " as fetched, " + std::to_string(r.deleted_with_root) + " with the root)";
    if (const std::string stray = unlisted_deletion(deleted, file_ids); !stray.empty()) {
        r.verdict = counts + ": the soak deleted " + stray + " but never listed it as saved";
    } else if (!r.events_without_file.empty()) {
        r.verdict = counts + ": " + std::to_string(r.events_without_file.size()) +
                    " CamEvent(s) name no saved file, first " + r.events_without_file.front();
    } else if (r.files_without_event.size() != counted_drops) {
        r.verdict = counts + ": " + std::to_string(r.files_without_event.size()) +
                    " file(s) without a CamEvent" +
                    (r.files_without_event.empty() ? std::string()
                                                   : ", first " + r.files_without_event.front()) +
                    ", expected exactly the counted drops";
    } else {
        r.ok = true;
        r.verdict = counts + ": CamEvents = files - drops";
    }
    return r;
}

}  // namespace fg::soak
