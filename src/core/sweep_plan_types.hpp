#pragma once
// The plain types of a sweep plan and of the mount's travel, shared by the
// configuration (core/config.hpp) and the sweep plan itself (core/sweep_plan.hpp).

#include <optional>

namespace fg {

/// [sweep] plan: who decides the next sweep position.
enum class SweepKind {
    Firmware,  ///< `p`: the controller advances to its next position (the original)
    Headings,  ///< the daemon drives `kd<h>` through a list of headings
};

/// One stop of a `headings` plan, as configured: "H[:DWELL_S[:CAPTURES]]".
struct SweepStop {
    double heading_deg = 0.0;       ///< normalised to [0, 360)
    std::optional<double> dwell_s;  ///< unset: [sweep] dwell_s
    std::optional<int> captures;    ///< unset: [sweep] captures

    bool operator==(const SweepStop&) const = default;
};

/// [motion] travel: whether the mount may turn through every heading.
enum class Travel {
    Continuous,  ///< slip ring: every move takes the short way round
    Limited,     ///< cable limit: never crosses the stop between limit_max and limit_min
};

/// The mount's travel. Limited: the reachable arc runs clockwise (increasing heading)
/// from limit_min_deg to limit_max_deg; the cable stop lies in the rest of the
/// circle. limit_min_deg == limit_max_deg: the whole circle, with the stop at that heading.
struct TravelSettings {
    Travel travel = Travel::Continuous;
    double limit_min_deg = 0.0;  ///< [0, 360)
    double limit_max_deg = 0.0;  ///< [0, 360)
};

}  // namespace fg
