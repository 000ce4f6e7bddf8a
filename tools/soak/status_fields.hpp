#pragma once
// Reading the daemon's Status JSON where any level may be missing or of another type (an
// older daemon, a Status cut short): the one lookup every evidence reader of the soak
// uses (fault_evidence, camera_evidence, serial_evidence).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace fg::soak {

/// The object at (*j)[key]; nullptr when j is null or not an object, or that is no object.
const nlohmann::json* object_field(const nlohmann::json* j, const std::string& key);

/// The integer at (*j)[key]; 0 when j is null or not an object, or that is no integer.
std::int64_t integer_field(const nlohmann::json* j, const std::string& key);

}  // namespace fg::soak
