#pragma once
// [motion] keys added after config_keys.cpp reached its size: arrival_tolerance_deg,
// reuse_rest, rest_line_max_age_ms.
// Kept apart so each area adds its keys in its own file.

#include <vector>

#include "core/config_keys.hpp"

namespace fg::config {

std::vector<GlobalKey> motion_arrival_keys();

}  // namespace fg::config
