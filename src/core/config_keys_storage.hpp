#pragma once
// [storage] retention keys (issue 10): max_total_mb, min_free_mb, max_age_days.
// Kept apart from config_keys.cpp so each area adds its keys in its own file.

#include <vector>

#include "core/config_keys.hpp"

namespace fg::config {

std::vector<GlobalKey> storage_retention_keys();

/// Inserts them after the last [storage] key of `all`, so --help and the docs list the
/// section once.
void insert_storage_retention_keys(std::vector<GlobalKey>& all);

}  // namespace fg::config
