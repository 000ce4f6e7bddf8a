#pragma once
// fg-soak: one soak from start to report. The tower (`firegimbal --sim`, the cameras of
// SoakOptions, back-to-back cycles) publishes through a BrokerGate to a private mosquitto
// on a free loopback port; its image root is a private tmpfs; the faults of the seed's
// schedule are injected one at a time, each after its gap, held, cleared and then
// watched until the tower recovered (recovery.hpp). At the end capture is paused, the
// backlog drained, the daemon stopped with SIGTERM and every file reconciled with every
// CamEvent (reconcile.hpp).
//
// Threads: run() on the caller's thread; the gate and the subscriber have their own.

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tools/soak/soak_options.hpp"
#include "tools/soak/soak_report.hpp"

namespace fg::soak {

class SoakRun {
  public:
    SoakRun(SoakOptions options, std::uint64_t seed);
    ~SoakRun();
    /// Throws std::runtime_error when the setup fails (no root, no mosquitto).
    SoakReport run();

  private:
    struct Parts;
    double now_s() const;
    void pump();
    void wait(std::chrono::milliseconds d);
    bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout);
    void handle_event(const nlohmann::json& e, double t_s);
    void handle_status(const nlohmann::json& s, double t_s);
    void check_daemon();
    void reconnect_subscriber();
    /// Injects, holds and clears the fault; returns the watch of its recovery.
    RecoveryWatch inject(const PlannedFault& f);
    void serial_fault(const std::string& what, std::chrono::milliseconds hold);
    void broker_fault(FaultKind kind, std::chrono::milliseconds hold);
    void daemon_fault(FaultKind kind, std::chrono::milliseconds hold);
    void credentials_fault(std::chrono::milliseconds hold);
    void read_only_fault(std::chrono::milliseconds hold);
    void root_deleted_fault(std::chrono::milliseconds hold);
    void serial_removed_fault(std::chrono::milliseconds hold);
    void telemetry_flood_fault(std::chrono::milliseconds hold);
    void camera_killed_fault(std::chrono::milliseconds hold);
    void camera_lossy_fault(std::chrono::milliseconds hold);
    void camera_absent_start_fault(std::chrono::milliseconds hold);
    void broker_down_restart_fault(std::chrono::milliseconds hold);
    void term_homing_fault(std::chrono::milliseconds hold);
    /// The broker started again, then reopen_gate().
    void broker_back();
    /// The soak's subscriber reconnected if it is not, then the gate opened.
    void reopen_gate();
    /// SIGTERM: the daemon must exit 0 within `timeout`; fails naming `what` if not.
    void term_daemon(const std::string& what, std::chrono::milliseconds timeout);
    /// Kills the GigE camera and starts it again losing `lost_per_thousand` stream packets.
    void restart_gige(int lost_per_thousand, const std::string& what);
    /// The aftermath of a GigE camera restart: the daemon's own reopen; completes `seen`.
    void expect_gige_reopen(const std::string& what, std::int64_t reopens_before,
                            const std::string& seen);
    /// After the recovery: runs the aftermath_ the fault left (what it must also have left
    /// behind: the refusal in Status, the journal and lock back in the recreated root, a
    /// reopen), which fails when that is missing and completes the fault's evidence.
    void check_aftermath();
    /// From now on, each live Status is tested by `shows`; awaited_seen_ says if one did.
    void await_status(std::function<bool(const nlohmann::json&)> shows);
    /// Waits up to kNoticeTimeout for that Status, then stops testing; fails naming
    /// `missing` (and the daemon's log) when none came.
    void expect_awaited(const std::string& missing);
    void fifo(const std::string& line);
    void drain_and_stop();
    SoakReport report();
    void fail(const std::string& why);

    SoakOptions opt_;
    std::uint64_t seed_;
    std::chrono::steady_clock::time_point epoch_;
    std::unique_ptr<Parts> parts_;
    std::vector<std::string> event_ids_;
    std::set<std::string> announced_;
    std::set<std::string> unannounced_when_deleted_;  ///< root_deleted took them first
    std::optional<RecoveryWatch> watch_;
    std::vector<FaultRecord> faults_;
    std::vector<std::string> failures_;
    std::optional<double> loop_lag_max_ms_;
    nlohmann::json last_status_;  ///< the latest live Status (null before the first)
    std::function<bool(const nlohmann::json&)> awaited_;
    bool awaited_seen_ = false;
    std::function<void()> aftermath_;  ///< set by the fault being injected, or empty
    bool daemon_expected_ = false;
    bool broker_down_ = false;
    bool gige_fault_ = false;  ///< a GigE camera fault from its injection to its aftermath
    bool drained_ = false;     ///< a Status: paused, no frame queued, no CamEvent unacknowledged
    bool healthy_ = false;     ///< the latest live Status was healthy
    double last_sample_s_ = -1.0;
    double last_scan_s_ = -1.0;
};

}  // namespace fg::soak
