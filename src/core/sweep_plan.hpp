#pragma once
// The sweep plan: where the next automatic-sweep cycle stops.
//
//   firmware: every cycle sends `p` and the controller picks the next position.
//   headings: the stops are a configured list (or start/step/count); each is visited
//             for `captures` cycles in a row, and the gimbal stays there at least
//             `dwell` after it first came to rest before moving on. After the last
//             stop the plan starts again at the first.
//
// Pure: the capture cycle (core/capture_cycle.hpp) asks it for the heading and tells it
// when a capture at the current stop finished or the stop could not be reached.
// Not thread-safe; the control thread owns it through the capture cycle.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/sweep_plan_types.hpp"
#include "core/time.hpp"

namespace fg {

struct SweepPlanSettings {
    SweepKind kind = SweepKind::Firmware;
    std::vector<SweepStop> stops;  ///< headings plan: at least one
    double dwell_s = 0.0;          ///< default dwell, s >= 0
    int captures = 1;              ///< default captures per stop, >= 1
    bool operator==(const SweepPlanSettings&) const = default;
};

class SweepPlan {
  public:
    /// Throws std::invalid_argument naming the problem: a headings plan without stops,
    /// a negative dwell, captures < 1, a non-finite heading. Headings are normalised.
    explicit SweepPlan(SweepPlanSettings settings = {});

    SweepKind kind() const { return s_.kind; }
    /// The current stop's heading; nullopt for a firmware plan.
    std::optional<double> heading() const;
    std::size_t index() const { return index_; }  ///< 0-based current stop
    std::size_t size() const { return s_.stops.size(); }
    int capture() const { return capture_; }  ///< captures done at the current stop
    int captures() const;                     ///< captures wanted at the current stop
    Millis dwell() const;                     ///< dwell at the current stop

    /// A capture at the current stop finished. True when that was its last one and the
    /// plan moved on to the next stop.
    bool on_captured();
    /// The current stop was not reached (stop timeout): move on to the next one.
    void skip();

  private:
    void next_stop();

    SweepPlanSettings s_;
    std::size_t index_ = 0;
    int capture_ = 0;
};

/// `count` stops from `start`, `step` apart (negative: counter-clockwise), normalised.
std::vector<SweepStop> stepped_stops(double start_deg, double step_deg, int count);

/// Parses a [sweep] headings value: items separated by commas and/or blanks, each
/// "HEADING[:DWELL_S[:CAPTURES]]" ("10, 100:5, 190::3", empty parts take the defaults).
/// HEADING is any finite decimal (normalised to [0, 360)); DWELL_S a decimal >= 0;
/// CAPTURES an integer in [1, 100]. The error names the item and what is allowed.
std::variant<std::vector<SweepStop>, std::string> parse_sweep_stops(std::string_view text);

/// The stops as an operator writes them back: "10, 100:5, 190::3".
std::string format_sweep_stops(const std::vector<SweepStop>& stops);

}  // namespace fg
