#pragma once
// [delivery] keys (issue 14, docs/delivery.md): mode, preview_px, preview_distance,
// preview_qos. Kept apart from config_keys.cpp so each area adds its keys in its own file.

#include <vector>

#include "core/config_keys.hpp"

namespace fg::config {

std::vector<GlobalKey> delivery_keys();

}  // namespace fg::config
