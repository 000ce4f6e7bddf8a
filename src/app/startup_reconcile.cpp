#include "app/startup_reconcile.hpp"

#include <spdlog/spdlog.h>

#include "app/broker_session.hpp"
#include "core/unannounced_files.hpp"
#include "io/saved_file_scan.hpp"

namespace fg {

std::size_t announce_unannounced_files(
    BrokerSession& broker, const std::string& tower, const std::filesystem::path& root,
    const std::map<std::string, std::vector<std::string>>& listing,
    const std::vector<std::string>& cameras) {
    OutboxStore& journal = broker.journal();
    const ReconcilePlan plan = plan_recovered_events(journal.announced(), listing, cameras);
    for (const auto& [camera, unix_ms] : plan.baselines) {
        if (auto err = journal.note_announced(camera, unix_ms); !err.empty())
            spdlog::warn("reconcile: camera {}: baseline not journaled: {}", camera, err);
    }
    for (const UnannouncedFile& f : plan.to_announce) {
        const SavedFileInfo info = inspect_saved_file(root / f.camera / f.name);
        if (!info.error.empty())
            spdlog::warn("reconcile: {}: width and height unknown (0): {}", f.name, info.error);
        CamEvent e;
        e.tower = tower;
        e.camera = f.camera;
        e.heading = kRecoveredHeading;
        e.timestamp = f.unix_ms;
        e.file = f.camera + "/" + f.name;
        e.bytes = info.bytes;
        e.width = info.width;
        e.height = info.height;
        e.cycle = 0;
        e.recovered = true;
        broker.publish_event(std::move(e));
    }
    if (!plan.to_announce.empty()) {
        spdlog::warn(
            "reconcile: {} image(s) under {} were saved but never announced (a crash "
            "before their CamEvent was journaled): announced now as recovered",
            plan.to_announce.size(), root.string());
    }
    return plan.to_announce.size();
}

}  // namespace fg
