#pragma once
// The modes and settings of the capture cycle (core/capture_cycle.hpp) and their one check.
// docs/capture-cycle.md has the rules; the daemon builds them from [capture], [motion],
// [sweep] and the cameras' frame timeouts.
//
// Pure: no I/O.

#include <vector>

#include "core/config.hpp"
#include "core/sweep_plan.hpp"
#include "core/sweep_plan_travel.hpp"
#include "core/time.hpp"

namespace fg {

enum class ControlMode { Sweep, Point, Pause };

/// "sweep", "point" or "pause": the Status `mode` field.
const char* to_string(ControlMode mode);

struct CycleSettings {
    Millis interval{10000};  ///< between cycle starts; 0 = back to back
    int settle_frames = 3;   ///< triggers dropped before the kept one
    Millis trigger_spacing{400};
    int stationary_is_moving = 1;
    double heading_tolerance_deg = 0.2;
    double arrival_tolerance_deg = 1.0;  ///< a kd leg rests this close to its heading
    int stable_samples = 3;
    Millis stop_delay{100};  ///< never trigger sooner after the stop request; min 100
    Millis stop_timeout{30000};
    SweepPlanSettings plan;  ///< [sweep]: firmware `p`, or a list of headings
    TravelSettings travel;   ///< [motion] travel: short way, or around the cable stop
    Millis resume_after{0};  ///< back to the sweep this long after a point; 0 = never
    /// After the kept trigger, the gimbal stays until every triggered camera answered
    /// (frame or final failure) or this long has passed; 0 = do not wait (unit tests).
    Millis kept_frame_wait{0};
    /// Longest wait of a due cycle for the encoder backlog; 0 = never wait.
    Millis backlog_wait{0};
    /// Rest reuse (core/rest_watch.hpp): a cycle at the last one's heading, the gimbal
    /// provably at rest since, sends no new stop. Off here (the unit tests' cycle is
    /// DESIGN 2.4's); the daemon's default comes from [motion] reuse_rest, which is on.
    bool reuse_rest = false;
    /// A reused rest triggers at once while its newest still line is at most this old;
    /// 0 = only on a line received after the previous kept trigger ([motion]
    /// rest_line_max_age_ms; docs/capture-cycle.md, Rest reuse).
    Millis rest_line_max_age{0};
};

/// stop_delay is raised to at least this (DESIGN.md 2.3: never trigger sooner).
inline constexpr Millis kMinStopDelay{100};

/// `s` with stop_delay raised to kMinStopDelay; throws std::invalid_argument naming a
/// setting outside its range.
CycleSettings validated_cycle_settings(CycleSettings s);

/// How long a cycle waits for the kept frames of `cameras` (the default camera when
/// empty): the slowest camera's queue of settle triggers, the kept trigger and its
/// retries, each up to its frame_timeout_ms, plus a second of margin.
Millis kept_frame_wait(const std::vector<CameraConfig>& cameras, int settle_frames);

}  // namespace fg
