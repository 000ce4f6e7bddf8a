#include "core/retention_policy.hpp"

#include <algorithm>
#include <set>

namespace fg {

namespace {

struct Planner {
    const ImageIndex& index;
    RetentionPlan plan;
    std::set<ImageKey> taken;

    void take(const ImageKey& key, const ImageEntry& entry, bool by_age) {
        plan.deletions.push_back({key, entry, by_age});
        plan.bytes += entry.bytes;
        if (entry.undelivered) ++plan.undelivered;
        taken.insert(key);
    }

    void by_age(UnixMs cutoff) {
        for (const auto& [key, entry] : index.entries()) {
            if (key.timestamp >= cutoff) break;  // oldest first: the rest are younger
            if (entry.undelivered || index.is_newest_of_camera(key)) continue;
            take(key, entry, true);
        }
    }

    /// Oldest first until `need` bytes are taken; only delivered or only undelivered images.
    std::uint64_t by_space(std::uint64_t need, bool undelivered) {
        for (const auto& [key, entry] : index.entries()) {
            if (need == 0) break;
            if (entry.undelivered != undelivered || taken.contains(key) ||
                index.is_newest_of_camera(key))
                continue;
            take(key, entry, false);
            need -= std::min(need, entry.bytes);
        }
        return need;
    }
};

}  // namespace

std::uint64_t retention_bytes_needed(const RetentionLimits& l, const RetentionState& s) {
    std::uint64_t need = 0;
    const std::uint64_t wanted = s.used_bytes + s.incoming_bytes;
    if (l.max_total_bytes > 0 && wanted > l.max_total_bytes) need = wanted - l.max_total_bytes;
    if (l.min_free_bytes > 0 && s.free_bytes) {
        const std::uint64_t free_wanted = l.min_free_bytes + s.incoming_bytes;
        if (*s.free_bytes < free_wanted) need = std::max(need, free_wanted - *s.free_bytes);
    }
    return need;
}

RetentionPlan plan_retention(const ImageIndex& index, const RetentionLimits& limits,
                             const RetentionState& state) {
    Planner p{index, {}, {}};
    if (limits.max_age_ms > 0) p.by_age(state.now - limits.max_age_ms);
    const std::uint64_t need = retention_bytes_needed(limits, state);
    std::uint64_t left = need - std::min(need, p.plan.bytes);
    left = p.by_space(left, false);
    left = p.by_space(left, true);
    p.plan.short_by = left;
    return std::move(p.plan);
}

}  // namespace fg
