// fg-soak: injecting and clearing each fault of the schedule (SoakRun::inject and its
// helpers; docs/reliability.md, Soak, the fault table). The driver's thread only: each
// helper holds the fault by pumping the subscriber (SoakRun::wait), so CamEvents and
// Status keep being counted while it lasts.

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <memory>

#include "tests/support/process.hpp"
#include "tools/soak/fault_evidence.hpp"
#include "tools/soak/serial_evidence.hpp"
#include "tools/soak/soak_parts.hpp"

namespace fg::soak {

using namespace std::chrono_literals;
using std::chrono::milliseconds;
namespace fs = std::filesystem;

namespace {

// A frozen link is noticed after about 2.6 x keepalive (docs/configuration.md).
constexpr milliseconds kFreezeBase{kKeepaliveS * 2600};

}  // namespace

void SoakRun::fifo(const std::string& line) {
    const fs::path path = parts_->dir.path() / "control";
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    const std::string text = line + "\n";
    if (fd < 0 || ::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        fail("cannot write '" + line + "' to the simulator's control FIFO " + path.string());
    if (fd >= 0) ::close(fd);
}

void SoakRun::await_status(std::function<bool(const nlohmann::json&)> shows) {
    awaited_ = std::move(shows);
    awaited_seen_ = false;
}

void SoakRun::serial_fault(const std::string& what, milliseconds hold) {
    fifo(what + " on");
    wait(hold);
    fifo(what + " off");
}

void SoakRun::broker_fault(FaultKind kind, milliseconds hold) {
    auto& broker = parts_->broker;
    parts_->gate.hold();
    if (kind == FaultKind::BrokerFreeze) {
        broker.pause();
        wait(kFreezeBase + hold);
        broker.resume();
    } else {
        broker_down_ = true;
        kind == FaultKind::BrokerKill ? broker.kill() : broker.stop();
        wait(hold);
        broker_back();
        return;
    }
    reopen_gate();
}

void SoakRun::broker_back() {
    parts_->broker.start();
    broker_down_ = false;
    reopen_gate();
}

void SoakRun::reopen_gate() {
    if (!parts_->subscriber.connected()) {
        try {
            parts_->subscriber.connect();
        } catch (const std::exception& e) {
            fail(e.what());
        }
    }
    parts_->gate.release();
}

// The operator changes the tower's password on the broker only; mosquitto 2 drops a
// client whose login no longer holds when it re-reads the file (SIGHUP). The soak's
// subscriber logs in as its own user and stays. Held until the daemon's log shows a
// login refused after the change, so the refusal really happened (a connection through
// the gate is not enough: on a busy machine its CONNECT can reach mosquitto after the
// restore and succeed); then restored, and the refusal must show in Status
// (its aftermath).
void SoakRun::credentials_fault(milliseconds hold) {
    auto& p = *parts_;
    const std::int64_t failed_before = failed_connects(last_status_);
    const std::uint64_t connections = p.gate.accepted();
    const auto refused_so_far = [&] {
        return refused_logins(fg::test::read_file(p.tower.log_path()));
    };
    const std::size_t refused_before = refused_so_far();
    try {
        fg::test::Mosquitto::add_password(p.passwords, kTower, kRevokedPassword);
        p.broker.reload();
        wait(hold);
        if (!wait_until([&] { return p.gate.accepted() > connections; }, kNoticeTimeout))
            fail(
                "credentials_revoked: the tower did not log in again within 30 s of the change "
                "(did mosquitto drop it?); broker log " +
                p.broker.log_path().string());
        if (!wait_until([&] { return refused_so_far() > refused_before; }, kNoticeTimeout))
            fail(
                "credentials_revoked: no refused login in the daemon's log within 30 s of "
                "the change; log " +
                p.tower.log_path().string());
        await_status([failed_before](const nlohmann::json& s) {
            return shows_refused_login(s, failed_before);
        });
        fg::test::Mosquitto::add_password(p.passwords, kTower, kTowerPassword);
        p.broker.reload();
    } catch (const std::exception& e) {
        fail(std::string("credentials_revoked: ") + e.what());
    }
    aftermath_ = [this] {
        expect_awaited(
            "credentials_revoked: no Status with broker.connected, more failed_connects than "
            "before and last_error \"not authorized\" after the restore");
    };
}

// Held for `hold` and until a Status says capture is held for it (the first frame saved
// after the change fails with EROFS), then released.
void SoakRun::read_only_fault(milliseconds hold) {
    try {
        await_status(shows_read_only_hold);
        parts_->read_only.engage();
        wait(hold);
        expect_awaited(
            "storage_readonly: no Status with capture_held \"storage read-only\" within " +
            std::to_string(kNoticeTimeout.count() / 1000) + " s");
        parts_->read_only.release();
    } catch (const std::exception& e) {
        fail(e.what());
    }
}

// The station cut off first (the gate held for `hold`), so the root goes while CamEvents
// of its newest images are still in the daemon's outbox: what it owes for files that are
// gone must arrive all the same. Cleared at once after the deletion (nothing to restore:
// the daemon recreates the root), and the gate opened again.
void SoakRun::root_deleted_fault(milliseconds hold) {
    parts_->gate.hold();
    wait(hold);
    try {
        std::size_t unannounced = 0;
        for (const auto& id : parts_->ledger.delete_root())
            if (!announced_.contains(id) && unannounced_when_deleted_.insert(id).second)
                ++unannounced;
        say("root_deleted: the root deleted; " + std::to_string(unannounced) +
            " of its images before their CamEvent came");
    } catch (const std::exception& e) {
        fail(e.what());
    }
    parts_->gate.release();
    aftermath_ = [this] {
        // The daemon looks every 5 s (docs/reliability.md, disk faults).
        const fs::path journal = parts_->root / ".outbox" / "outbox.journal";
        const fs::path lock = parts_->root / ".firegimbal.lock";
        if (!wait_until([&] { return fs::exists(journal) && fs::exists(lock); }, kNoticeTimeout))
            fail("root_deleted: " + journal.string() + " or " + lock.string() +
                 " not back within 30 s; log " + parts_->tower.log_path().string());
    };
}

namespace {

std::string link_target(const fs::path& link) {
    std::error_code ec;
    const auto target = fs::read_symlink(link, ec);
    return ec ? "(none: " + ec.message() + ")" : target.string();
}

bool link_gone(const fs::path& link) {
    std::error_code ec;
    return fs::symlink_status(link, ec).type() == fs::file_type::not_found;
}

}  // namespace

// The serial device removed, as a pulled USB cable: `unplug on` closes the simulator's
// pty (the kernel hangs up the daemon's descriptor and removes /dev/pts/N) and deletes
// the link the daemon opens. Held for `hold` and until Status has shown the loss (the
// error naming the device, capture held: serial_evidence.hpp); then `unplug off`
// re-creates the pty at the same link, and the daemon must reopen it by itself
// (its aftermath: serial_reopens up, within 30 s).
void SoakRun::serial_removed_fault(milliseconds hold) {
    const fs::path link = parts_->serial_link();
    const std::string before = link_target(link);
    const std::int64_t reopens_before = serial_reopens(last_status_);
    auto loss = std::make_shared<SerialLossEvidence>(link.string());
    await_status([loss](const nlohmann::json& s) {
        loss->on_status(s);
        return loss->complete();
    });
    fifo("unplug on");
    if (!wait_until([&] { return link_gone(link); }, 10s))
        fail("serial_removed: " + link.string() + " still there 10 s after `unplug on`; log " +
             parts_->tower.log_path().string());
    wait(hold);
    if (!wait_until([this] { return awaited_seen_; }, kNoticeTimeout))
        fail("serial_removed: no Status with serial_open false showing it (" + loss->summary() +
             ") within 30 s; log " + parts_->tower.log_path().string());
    fifo("unplug off");
    if (!wait_until([&] { return fs::exists(link); }, 10s))
        fail("serial_removed: " + link.string() + " not re-created 10 s after `unplug off`");
    const std::string seen = "device " + before + " removed (link gone), re-created as " +
                             link_target(link) + "; while gone: " + loss->summary() +
                             "; serial_reopens before: " + std::to_string(reopens_before);
    await_status([reopens_before](const nlohmann::json& s) {
        return shows_serial_reopened(s, reopens_before);
    });
    aftermath_ = [this, seen] {
        expect_awaited(
            "serial_removed: no Status with serial_open true and more serial_reopens within "
            "30 s of the re-creation");
        faults_.back().evidence = seen +
                                  ", after: " + std::to_string(serial_reopens(last_status_)) +
                                  " (the daemon reopened the same path)";
    };
}

// A flood of telemetry, 50 times the normal rate (`flood on`: 1000 lines/s). Held for
// `hold` and until Status counted kFloodLinesSeen more lines (serial_evidence.hpp);
// then `flood off`. At most 1 % of the flood's lines may be rejected.
void SoakRun::telemetry_flood_fault(milliseconds hold) {
    const TelemetryCount before = telemetry_count(last_status_);
    await_status([before](const nlohmann::json& s) { return shows_flood(s, before); });
    fifo("flood on");
    wait(hold);
    expect_awaited("telemetry_flood: no Status with " + std::to_string(kFloodLinesSeen) +
                   " more telemetry_lines within 30 s of `flood on`");
    const TelemetryCount after = telemetry_count(last_status_);
    fifo("flood off");
    if (const auto why = flood_failure(before, after); !why.empty()) fail(why);
    const std::string seen = "during the flood: " + flood_summary(before, after);
    aftermath_ = [this, seen] { faults_.back().evidence = seen; };
}

void SoakRun::expect_awaited(const std::string& missing) {
    if (!wait_until([this] { return awaited_seen_; }, kNoticeTimeout))
        fail(missing + "; log " + parts_->tower.log_path().string());
    awaited_ = nullptr;
}

void SoakRun::check_aftermath() {
    if (!aftermath_) return;
    const auto then = std::move(aftermath_);
    aftermath_ = nullptr;
    then();
}

RecoveryWatch SoakRun::inject(const PlannedFault& f) {
    gige_fault_ = is_gige_fault(f.kind);
    FaultRecord r;
    r.kind = f.kind;
    r.injected_s = now_s();
    say("fault " + std::to_string(faults_.size() + 1) + ": " + std::string(fault_name(f.kind)) +
        " at " + std::to_string(static_cast<int>(r.injected_s)) + " s for " +
        std::to_string(f.hold.count()) + " ms");
    switch (f.kind) {
        case FaultKind::SerialSilence:
            serial_fault("silence", f.hold);
            break;
        case FaultKind::SerialGarble:
            serial_fault("garble", f.hold);
            break;
        case FaultKind::SerialStall:
            serial_fault("stall", f.hold);
            break;
        case FaultKind::CameraOff: {
            const auto cams = camera_names(opt_.cameras);
            const std::string camera = cams[faults_.size() % cams.size()];
            fifo("camera " + camera + " off");
            wait(f.hold);
            fifo("camera " + camera + " on");
            break;
        }
        case FaultKind::BrokerKill:
        case FaultKind::BrokerStop:
        case FaultKind::BrokerFreeze:
            broker_fault(f.kind, f.hold);
            break;
        case FaultKind::DiskFull:
            parts_->ledger.fill();
            wait(f.hold);
            parts_->ledger.free();
            break;
        case FaultKind::DaemonKill:
        case FaultKind::DaemonTerm:
            daemon_fault(f.kind, f.hold);
            break;
        case FaultKind::CredentialsRevoked:
            credentials_fault(f.hold);
            break;
        case FaultKind::StorageReadOnly:
            read_only_fault(f.hold);
            break;
        case FaultKind::RootDeleted:
            root_deleted_fault(f.hold);
            break;
        case FaultKind::SerialRemoved:
            serial_removed_fault(f.hold);
            break;
        case FaultKind::CameraKilled:
            camera_killed_fault(f.hold);
            break;
        case FaultKind::TelemetryFlood:
            telemetry_flood_fault(f.hold);
            break;
        case FaultKind::CameraLossy:
            camera_lossy_fault(f.hold);
            break;
        case FaultKind::CameraAbsentStart:
            camera_absent_start_fault(f.hold);
            break;
        case FaultKind::BrokerDownRestart:
            broker_down_restart_fault(f.hold);
            break;
        case FaultKind::TermHoming:
            term_homing_fault(f.hold);
            break;
    }
    return RecoveryWatch(r, now_s(), wall_ms());  // cleared: now
}

}  // namespace fg::soak
