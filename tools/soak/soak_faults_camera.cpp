// fg-soak: the faults of the fake GigE camera (`arv-fake-gv-camera-0.8` on 127.0.0.2 in
// fg-soak's network namespace; docs/reliability.md, Soak): killed while streaming,
// restarted losing packets, absent when the daemon starts. The driver's thread only; each
// holds its fault by pumping the subscriber (SoakRun::wait).

#include <csignal>
#include <memory>

#include "tools/soak/camera_evidence.hpp"
#include "tools/soak/soak_parts.hpp"

namespace fg::soak {

using std::chrono::milliseconds;

void SoakRun::restart_gige(int lost_per_thousand, const std::string& what) {
    parts_->gige->kill();
    parts_->gige->lose_packets(lost_per_thousand);
    try {
        parts_->gige->start();
    } catch (const std::exception& e) {
        fail(what + ": the fake camera did not start again: " + e.what());
    }
}

// After a restart of the GigE camera: its aftermath waits for the daemon's own reopen
// (online, reopens above `reopens_before`, within 30 s) and completes the evidence.
void SoakRun::expect_gige_reopen(const std::string& what, std::int64_t reopens_before,
                                 const std::string& seen) {
    const std::string cam = kGigeCamera;
    await_status([cam, reopens_before](const nlohmann::json& s) {
        return shows_camera_reopened(s, cam, reopens_before);
    });
    aftermath_ = [this, what, seen] {
        expect_awaited(what +
                       ": no Status with the camera online and more reopens within 30 s of its "
                       "restart");
        faults_.back().evidence =
            seen + ", after: " + std::to_string(camera_reopens(last_status_, kGigeCamera)) +
            " (the daemon reopened it)";
    };
}

// The GigE camera's process SIGKILLed while the tower streams from it (the fake answers
// nothing from that instant: a pulled cable or a crashed camera). Held for `hold` and
// until Status shows it offline; then started again at the same address, and the daemon
// must reopen it by itself (the aftermath: its reopens up, within 30 s).
void SoakRun::camera_killed_fault(milliseconds hold) {
    const std::string cam = kGigeCamera;
    const std::int64_t reopens_before = camera_reopens(last_status_, cam);
    auto why = std::make_shared<std::string>();
    await_status([cam, why](const nlohmann::json& s) {
        if (camera_online(s, cam) != false) return false;
        *why = camera_state_reason(s, cam);
        return true;
    });
    parts_->gige->kill();
    wait(hold);
    expect_awaited("camera_killed: no Status with cameras_online." + cam + " false within 30 s");
    restart_gige(0, "camera_killed");
    expect_gige_reopen("camera_killed", reopens_before,
                       "while dead: cameras_online." + cam + " false, state_reason \"" + *why +
                           "\"; reopens before: " + std::to_string(reopens_before));
}

// Incomplete frames: the camera restarted losing a tenth of its stream packets (the
// fake's -r, as a bad cable or a congested switch does). The daemon must see the restart
// (triggers answered by no frame), reopen it and count the frames that arrive incomplete
// or not at all, its kept frames coming by re-triggers or counted failed (never a partial
// file). Held for `hold` and until Status shows those losses; then restarted without the
// loss, and the daemon must reopen it again (the aftermath).
void SoakRun::camera_lossy_fault(milliseconds hold) {
    const std::string cam = kGigeCamera;
    auto lossy = std::make_shared<LossyFramesEvidence>(cam, camera_reopens(last_status_, cam));
    await_status([lossy](const nlohmann::json& s) {
        lossy->on_status(s);
        return lossy->complete();
    });
    restart_gige(kLostPerThousand, "camera_lossy");
    wait(hold);
    if (!wait_until([this] { return awaited_seen_; }, kNoticeTimeout))
        fail("camera_lossy: no Status with camera_counters." + cam +
             ".reopens up and frames incomplete or timed out after the reopen within 30 s of "
             "its restart losing packets (" +
             lossy->summary() + "); log " + parts_->tower.log_path().string());
    awaited_ = nullptr;
    const std::int64_t reopens_lossy = camera_reopens(last_status_, cam);
    restart_gige(0, "camera_lossy");
    expect_gige_reopen("camera_lossy", reopens_lossy,
                       "losing " + std::to_string(kLostPerThousand) +
                           "/1000 packets: " + lossy->summary() + "; restarted without loss");
}

// The daemon started while the camera is down (a camera powered later than the tower, or
// dead at boot): the daemon is SIGTERMed, the camera killed, the daemon started again. It
// must come up without it and say so (offline, with a reason); held for `hold` and until
// that Status; then the camera started, and the daemon must open it by itself and
// capture from it (the aftermath: online, frames delivered).
void SoakRun::camera_absent_start_fault(milliseconds hold) {
    const std::string cam = kGigeCamera;
    daemon_expected_ = false;
    term_daemon("camera_absent_start", milliseconds(30000));
    parts_->gige->kill();
    auto why = std::make_shared<std::string>();
    await_status([cam, why](const nlohmann::json& s) {
        if (!shows_open_failed(s, cam)) return false;
        *why = camera_state_reason(s, cam);
        return true;
    });
    parts_->tower.start(now_s());
    daemon_expected_ = true;
    wait(hold);
    expect_awaited(
        "camera_absent_start: no Status of the daemon started without the camera "
        "showing cameras_online." +
        cam + " false within 30 s");
    restart_gige(0, "camera_absent_start");
    const std::string seen =
        "started without it: cameras_online." + cam + " false, state_reason \"" + *why + "\"";
    await_status([cam](const nlohmann::json& s) { return shows_camera_delivering(s, cam); });
    aftermath_ = [this, seen] {
        expect_awaited(
            "camera_absent_start: no Status with the camera online and a frame delivered "
            "within 30 s of its start");
        faults_.back().evidence =
            seen + "; after it came: online, delivering (the daemon opened it)";
    };
}

}  // namespace fg::soak
