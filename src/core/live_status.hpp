#pragma once
// The Status block of issue 10 items 5-7 (docs/mqtt-api.md): the clock's trust,
// the last SIGHUP reload, and the metrics textfile. One struct so Status gains
// one member and one JSON call.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/clock_trust.hpp"
#include "core/time.hpp"

namespace fg {

struct ReloadStatus {
    std::uint64_t reloads = 0;      ///< SIGHUPs whose file was accepted
    std::uint64_t failures = 0;     ///< SIGHUPs whose file was rejected
    std::optional<UnixMs> last_at;  ///< the last SIGHUP
    std::string last_error;         ///< the last rejection's messages; empty: none
    std::vector<std::string>
        restart_needed;  ///< keys changed in the file that only a restart applies
};

struct LiveStatus {
    ClockTrust clock;
    ReloadStatus reload;
    std::string metrics_error;  ///< the last failed textfile write; empty: none
};

}  // namespace fg
