#pragma once
// Status's issue 10 block as JSON (docs/mqtt-api.md "clock", "reload", "metrics").

#include <nlohmann/json.hpp>

#include "core/live_status.hpp"

namespace fg {

/// Adds "clock", "reload" and "metrics" to a Status object.
void add_live_status(const LiveStatus& s, nlohmann::ordered_json& j);

}  // namespace fg
