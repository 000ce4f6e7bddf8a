#pragma once
// fg-soak: when did the tower recover from one fault? Pure: times are passed in.
//
// From the moment the fault is cleared (the serial line switched off, the broker back
// and reachable, the disk freed, the daemon started again), three times:
//   to_event   the first CamEvent the subscriber receives (maybe an old one resent)
//   to_frame   the first CamEvent of a frame triggered after the clear (its `timestamp`,
//              the trigger's wall-clock ms, is later than the clear's): capture works
//   to_healthy the first live Status that is healthy (status_is_healthy)
// The fault's recovery time is the later of to_frame and to_healthy.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/time.hpp"
#include "tools/soak/fault_schedule.hpp"

namespace fg::soak {

/// Serial port open, every camera online, no motor fault, capture not held.
bool status_is_healthy(const nlohmann::json& status);

struct FaultRecord {
    FaultKind kind{};
    double injected_s = 0.0;  ///< seconds since the soak began
    double cleared_s = 0.0;
    std::optional<double> to_event_s;
    std::optional<double> to_frame_s;
    std::optional<double> to_healthy_s;
    /// What the daemon showed of the fault beyond recovering (serial_removed: the device
    /// paths and the Status fields seen); empty for the kinds that record none.
    std::string evidence;

    bool recovered() const { return to_frame_s && to_healthy_s; }
    /// The later of to_frame and to_healthy; nullopt until both happened.
    std::optional<double> recovery_s() const;
};

class RecoveryWatch {
  public:
    /// The fault was cleared at `t_s` (soak seconds), wall clock `wall_ms`.
    RecoveryWatch(FaultRecord record, double t_s, UnixMs wall_ms);
    /// A CamEvent arrived at t_s whose frame was triggered at `trigger_ms`; what arrived
    /// before the clear is ignored (it tells nothing of the recovery).
    void on_event(double t_s, UnixMs trigger_ms);
    /// A live (not retained) Status arrived at t_s.
    void on_status(double t_s, bool healthy);
    bool done() const { return record_.recovered() && record_.to_event_s; }
    const FaultRecord& record() const { return record_; }

  private:
    FaultRecord record_;
    UnixMs cleared_wall_ms_;
};

}  // namespace fg::soak
