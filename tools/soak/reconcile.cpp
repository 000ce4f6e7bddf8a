#include "tools/soak/reconcile.hpp"

#include <algorithm>
#include <iterator>

namespace fg::soak {

Reconciliation reconcile(const std::vector<std::string>& event_ids,
                         const std::set<std::string>& file_ids, std::uint64_t counted_drops) {
    Reconciliation r;
    const std::set<std::string> unique(event_ids.begin(), event_ids.end());
    r.events_received = event_ids.size();
    r.events_unique = unique.size();
    r.files = file_ids.size();
    r.counted_drops = counted_drops;
    std::set_difference(file_ids.begin(), file_ids.end(), unique.begin(), unique.end(),
                        std::back_inserter(r.files_without_event));
    std::set_difference(unique.begin(), unique.end(), file_ids.begin(), file_ids.end(),
                        std::back_inserter(r.events_without_file));
    const std::string counts = std::to_string(r.events_unique) + " CamEvents, " +
                               std::to_string(r.files) + " files, " +
                               std::to_string(counted_drops) + " counted drops";
    if (!r.events_without_file.empty()) {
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
