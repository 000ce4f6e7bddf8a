// Daemon: the panorama (issue 14, docs/delivery.md "Panorama"). An encoder worker made
// and saved it (io/panorama_maker); here, on the control thread, it is counted and
// published retained on Panorama/<camera>, best effort: never through the outbox.

#include <spdlog/spdlog.h>

#include "app/daemon.hpp"

namespace fg {

void Daemon::on_panorama(const MadePanorama& m) {
    if (!m.error.empty()) {
        ++counters_.panoramas_failed;
        record_error("camera " + m.camera + ": " + m.error);
        return;
    }
    ++counters_.panoramas_saved;
    if (!m.warning.empty())
        record_error("camera " + m.camera + ": panorama saved, but " + m.warning);
    spdlog::info("panorama: saved {} (lap {}, {} stop(s) with a frame, {}x{}, {} bytes)",
                 m.relative_path, m.lap, m.tiles, m.width, m.height, m.payload.size());
    if (!broker_->broker_state().connected) {
        // The retained copy on the broker stays the previous lap's until the next one.
        ++counters_.panoramas_failed;
        spdlog::debug("panorama {} not published: broker not connected", m.relative_path);
        return;
    }
    broker_->publish_direct("Panorama/" + m.camera, m.payload, 1, true);
}

}  // namespace fg
