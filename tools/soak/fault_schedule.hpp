#pragma once
// fg-soak: which faults a soak injects, in what order, how far apart and for how long,
// all from one seed, so a failed soak can be run again exactly (`--seed N`). Pure.
//
// The faults come in rounds: each round is every enabled kind once, in an order shuffled
// from the seed, so even a short soak sees every kind. Before each fault the soak waits
// `gap` (after the previous fault recovered), and holds the fault for `hold`. The numbers
// come from SplitMix64, not std::uniform_int_distribution, whose output differs between
// standard libraries: the same seed is the same soak on every machine.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/time.hpp"

namespace fg::soak {

enum class FaultKind {
    SerialSilence,       ///< `[sim] control_fifo`: `silence on` ... `silence off`
    SerialGarble,        ///< `garble on` ... `garble off`
    SerialStall,         ///< `stall on` ... `stall off`
    CameraOff,           ///< `camera NAME off` ... `camera NAME on`, the cameras in turn
    BrokerKill,          ///< SIGKILL, restarted without persistence after `hold`
    BrokerStop,          ///< SIGTERM, restarted without persistence after `hold`
    BrokerFreeze,        ///< SIGSTOP for 1.5 x keepalive + `hold`, then SIGCONT
    DiskFull,            ///< the image root's tmpfs filled for `hold`, then freed
    DaemonKill,          ///< SIGKILL of firegimbal, restarted after `hold`
    DaemonTerm,          ///< SIGTERM (must exit 0), restarted after `hold`
    CredentialsRevoked,  ///< the tower's broker password changed + SIGHUP; restored after
    StorageReadOnly,     ///< a read-only view mounted over the image root; unmounted after
    RootDeleted,         ///< the image root deleted (at once; the daemon recreates it)
    SerialRemoved,       ///< `unplug on` (pty and link gone) ... `unplug off` (re-created)
    CameraKilled,        ///< SIGKILL of the fake GigE camera while streaming; restarted
    TelemetryFlood,      ///< `flood on` (1000 lines/s) ... `flood off`
    CameraLossy,         ///< the GigE camera restarted losing packets (`-r`); then without
    BrokerDownRestart,   ///< broker down; the daemon SIGTERMed and started again; broker back
    CameraAbsentStart,   ///< the daemon restarted without the GigE camera; the camera back
    TermHoming,          ///< `init` Command; SIGTERM during the homing wait; started again
};

/// camera_killed, camera_lossy, camera_absent_start: the kinds of the fake GigE camera.
bool is_gige_fault(FaultKind kind);
/// Every kind, in the enum's order.
const std::vector<FaultKind>& all_fault_kinds();
/// "serial_silence", "broker_kill", ...: the names of the report and of `--faults`.
std::string_view fault_name(FaultKind kind);
std::optional<FaultKind> fault_from_name(std::string_view name);
/// A comma-separated list of names; the error names the bad one and lists the allowed.
std::vector<FaultKind> parse_fault_list(std::string_view list);

struct PlannedFault {
    FaultKind kind{};
    Millis gap{0};   ///< wait before injecting it
    Millis hold{0};  ///< how long the fault lasts
};

struct ScheduleSettings {
    std::vector<FaultKind> kinds = all_fault_kinds();
    // A round of all 20 kinds fits the 5-minute CI soak with these (docs/reliability.md).
    Millis min_gap{3000};
    Millis max_gap{8000};
    Millis min_hold{1000};
    Millis max_hold{4000};
};

/// SplitMix64 (Steele, Lea, Flood 2014): small, fast and the same everywhere.
class SplitMix64 {
  public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next();
    /// Uniform in [lo, hi] (hi >= lo); the modulo bias is below 2^-40 for our ranges.
    std::int64_t between(std::int64_t lo, std::int64_t hi);

  private:
    std::uint64_t state_;
};

/// The first `count` faults of the soak with this seed. Throws std::invalid_argument
/// when no kind is enabled or a range is reversed.
std::vector<PlannedFault> plan_faults(std::uint64_t seed, const ScheduleSettings& settings,
                                      std::size_t count);

}  // namespace fg::soak
