#pragma once
// When a camera's lap of the sweep plan is complete (issue 14, docs/delivery.md
// "Panorama"): told the plan stop of each frame that camera saves, in the order it saved
// them, it says whether to keep the tile and whether the lap is to be composed now. Pure;
// one per camera (the encoder pool saves one camera's frames in order).
//
//   the plan's last stop arrives         keep it, then compose: the lap is complete
//   a stop before the previous one       compose what was collected first (the plan
//                                        wrapped: its last stop was skipped), then keep
//                                        it as the first tile of the next lap
//   the last stop again, right after     drop it: a repeat capture (captures > 1) of the
//   its lap was composed                 lap just composed, not the start of a new one
//   anything else                        keep it (a repeat capture replaces the tile)

#include <cstddef>
#include <optional>

namespace fg {

enum class LapStep {
    Keep,             ///< add the tile to the lap
    KeepThenCompose,  ///< add it, then compose the lap
    ComposeThenKeep,  ///< compose the lap collected so far, then start a new one with it
    Drop,             ///< not part of any lap
};

class PanoramaLap {
  public:
    /// `stops`: the plan's number of stops (>= 1).
    explicit PanoramaLap(std::size_t stops) : stops_(stops) {}

    /// The next saved frame belongs to plan stop `stop` (< stops).
    LapStep on_tile(std::size_t stop);
    /// How many tiles the current lap holds (after the step's keep / compose is applied).
    std::size_t collected() const { return collected_; }

  private:
    std::size_t stops_;
    std::optional<std::size_t> previous_;  ///< the stop of the previous kept tile
    bool just_composed_ = false;           ///< the previous tile completed a lap
    std::size_t collected_ = 0;            ///< distinct stops in the current lap (at most)
};

}  // namespace fg
