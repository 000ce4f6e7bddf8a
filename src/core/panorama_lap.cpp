#include "core/panorama_lap.hpp"

namespace fg {

LapStep PanoramaLap::on_tile(std::size_t stop) {
    const std::size_t last = stops_ - 1;
    // just_composed_ is only set by the last stop. A one-stop plan has no "again": every
    // capture there is a lap.
    if (stops_ > 1 && just_composed_ && previous_ == stop) return LapStep::Drop;
    const bool wrapped = collected_ > 0 && previous_ && stop < *previous_;
    if (wrapped) collected_ = 0;
    if (collected_ == 0 || previous_ != stop) ++collected_;
    previous_ = stop;
    just_composed_ = stop == last;
    if (just_composed_) {
        collected_ = 0;
        return LapStep::KeepThenCompose;  // (stop < previous is impossible for the last)
    }
    return wrapped ? LapStep::ComposeThenKeep : LapStep::Keep;
}

}  // namespace fg
