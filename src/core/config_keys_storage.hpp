#pragma once
// [storage] retention keys (issue 10): max_total_mb, min_free_mb, max_age_days.
// Kept apart from config_keys.cpp so each area adds its keys in its own file.

#include <string_view>
#include <vector>

#include "core/config_keys.hpp"

namespace fg::config {

std::vector<GlobalKey> storage_retention_keys();

/// Inserts `keys` after the last key of `section` in `all`, so --help and the docs list
/// each section once (used by every area's own key file).
void insert_after_section(std::vector<GlobalKey>& all, std::string_view section,
                          const std::vector<GlobalKey>& keys);

}  // namespace fg::config
