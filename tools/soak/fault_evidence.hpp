#pragma once
// fg-soak: what the daemon must show in Status of the faults it can report, beyond
// recovering (recovery.hpp). Pure: given a Status, says whether it shows it.
//
//   credentials_revoked  after the password is restored: connected again, more failed
//                        connects than before the fault, and `broker.last_error` naming
//                        the refusal ("not authorized": mosquitto 2's CONNACK)
//                        (while revoked, the tower cannot publish Status: its log shows
//                        each refused login, refused_logins)
//   storage_readonly     while the view is read-only: `capture_held` "storage read-only"

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string_view>

namespace fg::soak {

/// Status `broker.failed_connects`; 0 when absent (before the first Status).
std::int64_t failed_connects(const nlohmann::json& status);
/// The refused login shows: connected, failed_connects > `failed_before`, last_error
/// names "not authorized".
bool shows_refused_login(const nlohmann::json& status, std::int64_t failed_before);
/// How often `what` occurs in `text` (not overlapping).
std::size_t occurrences(std::string_view text, std::string_view what);
/// How many refused logins the daemon's log shows (it logs each one, with mosquitto 2's
/// "not authorized").
std::size_t refused_logins(std::string_view daemon_log);
/// Capture is held because the storage is read-only.
bool shows_read_only_hold(const nlohmann::json& status);

}  // namespace fg::soak
