#pragma once
// The JSON the daemon publishes (docs/mqtt-api.md): CamEvent and Status.
// Field names and types are a contract with ground stations: change none.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/live_status.hpp"
#include "core/loop_lag.hpp"
#include "core/telemetry.hpp"
#include "core/time.hpp"

namespace fg {

struct CamEvent {
    std::string tower;
    std::string camera;
    int heading = 0;       ///< degrees x 10
    UnixMs timestamp = 0;  ///< equals the file's name
    std::string file;      ///< "<CAMERA>/<timestamp>.jxl", relative to [storage] root
    std::uint64_t bytes = 0;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint64_t cycle = 0;
    // Added by issue 4, after the original fields:
    std::string id;         ///< unique per saved file, the same on every resend: "<tower>/<file>"
    std::uint64_t seq = 0;  ///< per-tower sequence number, increasing, kept across restarts
    /// Issue 9: announced at start-up for a file saved before a crash whose CamEvent was
    /// never journaled; heading is then kRecoveredHeading and cycle 0. JSON only when true.
    bool recovered = false;
    /// Issue 10: false when the wall clock was not trusted at the trigger ([clock]
    /// unsynced = flag). JSON `"clock_trusted": false` only when false.
    bool clock_trusted = true;
    /// Issue 14: a preview of this image was published on Preview/<camera> just before
    /// this CamEvent ([delivery] mode = preview). JSON `"preview": true` only when true.
    bool preview = false;
};

/// The heading of a recovered CamEvent: unknown (the trigger's heading was never stored).
inline constexpr int kRecoveredHeading = -1;

std::string to_json(const CamEvent& e);

struct Counters {
    std::uint64_t telemetry_lines = 0;
    std::uint64_t telemetry_rejected = 0;
    std::uint64_t frames_saved = 0;
    std::uint64_t frames_dropped = 0;
    std::uint64_t frames_failed = 0;
    std::uint64_t events_published = 0;
    std::uint64_t events_dropped = 0;
    std::uint64_t cycles_completed = 0;
    std::uint64_t cycles_aborted = 0;
    std::uint64_t serial_reopens = 0;  ///< successful serial opens after the first
    std::uint64_t commands_refused =
        0;  ///< Command payloads refused before running (bad, retained)
    std::uint64_t journal_records_skipped = 0;  ///< damaged outbox journal stretches at start
    std::uint64_t serial_commands_dropped = 0;  ///< motor commands not sent: port closed
    // Back-pressure (core/backlog_wait.hpp): due cycles that waited for the encoders,
    // those the bound let go anyway, and the time they waited.
    std::uint64_t backlog_waits = 0;
    std::uint64_t backlog_waits_expired = 0;
    std::uint64_t backlog_wait_ms = 0;
    // Issue 10, storage retention (docs/operations.md "Storage retention and a full disk"):
    std::uint64_t images_deleted = 0;       ///< images deleted by retention
    std::uint64_t bytes_deleted = 0;        ///< their bytes
    std::uint64_t undelivered_deleted = 0;  ///< of them, deleted while their CamEvent was queued
    // Issue 14, [delivery] mode = preview (docs/delivery.md):
    std::uint64_t previews_sent = 0;    ///< previews the link reported sent
    std::uint64_t previews_failed = 0;  ///< previews not made or not sent
    // Issue 14, [delivery] mode = full and fetch (app/image_lane.hpp):
    std::uint64_t chunks_sent = 0;       ///< Image chunks the broker acknowledged
    std::uint64_t chunk_bytes_sent = 0;  ///< their image bytes
    std::uint64_t images_sent = 0;       ///< files whose last queued chunk was acknowledged
    std::uint64_t chunks_failed = 0;     ///< chunks dropped: file gone or unreadable, lane full
    // Issue 14, the panorama (docs/delivery.md "Panorama"):
    std::uint64_t panoramas_saved = 0;   ///< panoramas saved under <root>/panorama/
    std::uint64_t panoramas_failed = 0;  ///< a tile or strip not made or saved, or not published
};

/// The storage root as Status reports it (issue 10): gauges, not counters.
struct StorageGauges {
    double used_mb = 0.0;           ///< MiB of images under the root (the retention index)
    std::optional<double> free_mb;  ///< MiB free on its filesystem; null before the first check
    std::size_t files = 0;          ///< images under the root
};

/// One camera's counters as Status reports them (issue 3, docs/cameras.md).
struct CameraCounters {
    std::uint64_t frames_delivered = 0;   ///< kept frames handed to the encoder queue
    std::uint64_t settle_frames = 0;      ///< settle frames received and dropped
    std::uint64_t triggers_dropped = 0;   ///< triggers refused: camera offline or queue full
    std::uint64_t frame_timeouts = 0;     ///< triggers with no frame within frame_timeout_ms
    std::uint64_t frames_incomplete = 0;  ///< frames with a bad status, size or format
    std::uint64_t frame_retries = 0;      ///< re-triggers of a missing or incomplete kept frame
    std::uint64_t frames_failed = 0;      ///< kept frames given up after every retry
    std::uint64_t reopens = 0;            ///< successful opens after the camera was lost
    std::uint64_t open_failures = 0;      ///< open attempts that failed
    std::string state_reason;             ///< why it is offline; empty while online
};

/// The broker connection as Status reports it (issue 4).
struct BrokerState {
    bool connected = false;
    std::string uri;                           ///< the broker in use or last tried
    std::optional<UnixMs> disconnected_since;  ///< null while connected
    std::string last_error;                    ///< last connect/connection error; empty: none
    std::optional<UnixMs> last_error_at;
    std::uint64_t failed_connects = 0;  ///< connect attempts refused or failed since start
    std::uint64_t reconnects = 0;       ///< successful connects after the first
};

/// Sweep plan, homing and motor health (issue 5, docs/operations.md "Status fields").
struct MotionStatus {
    std::string plan = "firmware";    ///< [sweep] plan: "firmware" | "headings"
    std::size_t stop_index = 0;       ///< headings: current stop, 0-based
    std::size_t stops = 0;            ///< headings: number of stops
    int capture = 0;                  ///< captures done at the current stop
    int captures = 1;                 ///< captures wanted at the current stop
    std::optional<double> heading;    ///< headings: the current stop's heading
    std::optional<UnixMs> resume_at;  ///< when a pointed gimbal returns to the sweep
    std::string capture_held;   ///< why capture is held ("homing", "fault: stall"); empty: not
    bool homing = false;        ///< the endstop sequence is running
    std::string homing_step;    ///< the last line sent ("q"), empty before the first
    int homing_step_index = 0;  ///< 1-based index of homing_step
    int homing_steps = 0;
    std::optional<UnixMs> homing_wait_until;  ///< the wait's end while waiting
    std::string homing_result = "never";  ///< "never" | "running" | "done" | "cancelled" | "failed"
    bool position_trusted = true;
    std::vector<std::string> faults;    ///< active: "stall", "deviation", ...
    std::vector<std::string> warnings;  ///< active: "temp_high", ...
    std::string last_fault;             ///< the latest fault's message; empty: none yet
};

struct StatusReport {
    std::string tower;
    std::string version;
    std::string mode;  ///< "sweep" | "point" | "pause"
    std::optional<double> target_heading;
    std::optional<MotorTelemetry> telemetry;  ///< null until the first valid line
    bool serial_open = false;
    std::map<std::string, bool> cameras_online;
    std::map<std::string, std::size_t> queue_depths;
    std::size_t encoder_backlog = 0;  ///< frames queued for the encoders, every camera
    std::size_t outbox_depth = 0;
    std::size_t image_backlog = 0;  ///< Image chunks waiting or in flight (issue 14)
    Counters counters;
    std::string last_error;  ///< empty: none
    double uptime_s = 0.0;
    BrokerState broker;
    std::size_t outbox_bytes = 0;
    std::map<std::string, CameraCounters> camera_counters;  ///< issue 3: per camera
    MotionStatus motion;    ///< issue 5: "sweep", "homing", "health", "capture_held"
    StorageGauges storage;  ///< issue 10: "storage"
    LiveStatus live;        ///< issue 10: "clock", "reload", "metrics"
    LoopLag loop;           ///< issue 11: "loop", the control loop's timer lateness
};

std::string to_json(const StatusReport& s);

/// A CamEvent's `id`: "<tower>/<file>", the same on every resend (and in its preview).
std::string event_id(const std::string& tower, const std::string& file);

/// The topic for a leaf ("CamEvent", "Status", ...): GGS/FWT/<tower>/<leaf>.
std::string topic_for(const std::string& tower, const std::string& leaf);

}  // namespace fg
