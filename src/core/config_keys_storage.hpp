#pragma once
// [storage] retention keys (issue 10): max_total_mb, min_free_mb, max_age_days.
// Kept apart from config_keys.cpp so each area adds its keys in its own file.

#include <vector>

#include "core/config_keys.hpp"

namespace fg::config {

std::vector<GlobalKey> storage_retention_keys();

}  // namespace fg::config
