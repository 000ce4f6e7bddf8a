#pragma once
// Which saved images to delete so the storage root stays within its limits
// ([storage] max_total_mb, min_free_mb, max_age_days; docs/operations.md
// "Storage retention and a full disk"). Pure: the caller passes the index,
// the free space and the time, and deletes what the plan names.
//
// Order:
//   1. Age: every image older than max_age, oldest first, except a camera's
//      newest image and an image whose CamEvent is still in the outbox (age
//      is no emergency: it waits until the event is delivered).
//   2. Space: until the images plus the write about to happen fit in
//      max_total and leave min_free free: the oldest first across cameras,
//      delivered images first; images whose CamEvent is still in the outbox
//      only when no delivered one is left (counted as undelivered).
//   A camera's newest image is never deleted: when only those are left the
//   limits are not met (short_by says by how much) and a write may fail as
//   disk full, which the daemon reports.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/image_index.hpp"
#include "core/time.hpp"

namespace fg {

struct RetentionLimits {
    std::uint64_t max_total_bytes = 0;  ///< 0 = no limit
    std::uint64_t min_free_bytes = 0;   ///< 0 = no limit
    std::int64_t max_age_ms = 0;        ///< 0 = keep forever
    bool any() const { return max_total_bytes > 0 || min_free_bytes > 0 || max_age_ms > 0; }
};

struct RetentionState {
    std::uint64_t used_bytes = 0;             ///< the images' bytes plus writes reserved
    std::optional<std::uint64_t> free_bytes;  ///< free space for us; nullopt: unknown (not checked)
    UnixMs now = 0;
    std::uint64_t incoming_bytes = 0;  ///< the write about to happen (0 on a timer sweep)
};

struct RetentionPlan {
    struct Deletion {
        ImageKey key;
        ImageEntry entry;
        bool by_age = false;
    };
    std::vector<Deletion> deletions;  ///< in this order
    std::uint64_t bytes = 0;
    std::uint64_t undelivered = 0;  ///< deletions whose CamEvent was still in the outbox
    std::uint64_t short_by = 0;     ///< bytes the limits still lack after every deletion
};

/// The bytes to free so `state` meets the space limits (0 when it does).
std::uint64_t retention_bytes_needed(const RetentionLimits& limits, const RetentionState& state);

RetentionPlan plan_retention(const ImageIndex& index, const RetentionLimits& limits,
                             const RetentionState& state);

}  // namespace fg
