#include "core/unannounced_files.hpp"

#include <algorithm>
#include <charconv>

namespace fg {

std::optional<UnixMs> saved_file_timestamp(std::string_view name) {
    constexpr std::string_view kExt = ".jxl";
    if (!name.ends_with(kExt)) return std::nullopt;
    const std::string_view digits = name.substr(0, name.size() - kExt.size());
    if (digits.empty() || digits.front() < '0' || digits.front() > '9') return std::nullopt;
    if (digits.size() > 1 && digits.front() == '0') return std::nullopt;  // not a name we write
    UnixMs ms = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), ms);
    if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
    return ms;
}

ReconcilePlan plan_recovered_events(const std::map<std::string, UnixMs>& announced,
                                    const std::map<std::string, std::vector<std::string>>& listing,
                                    const std::vector<std::string>& cameras) {
    ReconcilePlan plan;
    for (const auto& camera : cameras) {
        if (!announced.count(camera) && !listing.count(camera)) plan.baselines[camera] = 0;
    }
    for (const auto& [camera, names] : listing) {
        std::vector<UnannouncedFile> files;
        for (const auto& name : names) {
            if (const auto ms = saved_file_timestamp(name)) files.push_back({camera, *ms, name});
        }
        std::sort(files.begin(), files.end(),
                  [](const auto& a, const auto& b) { return a.unix_ms < b.unix_ms; });
        const auto mark = announced.find(camera);
        if (mark == announced.end()) {
            plan.baselines[camera] = files.empty() ? 0 : files.back().unix_ms;
            continue;
        }
        for (auto& f : files) {
            if (f.unix_ms > mark->second) plan.to_announce.push_back(std::move(f));
        }
    }
    return plan;
}

}  // namespace fg
