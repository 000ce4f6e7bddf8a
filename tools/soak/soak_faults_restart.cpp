// fg-soak: the faults that stop the daemon (docs/reliability.md, Soak): SIGKILL, SIGTERM,
// SIGTERM during a broker outage with a start while the broker is still down, and SIGTERM
// during homing. The driver's thread only; each holds its fault by pumping the subscriber
// (SoakRun::wait).

#include <csignal>

#include "tests/support/process.hpp"
#include "tools/soak/restart_evidence.hpp"
#include "tools/soak/soak_parts.hpp"

namespace fg::soak {

using namespace std::chrono_literals;
using std::chrono::milliseconds;

void SoakRun::term_daemon(const std::string& what, milliseconds timeout) {
    const auto code = parts_->tower.stop(SIGTERM, timeout, now_s(), what);
    if (code != 0)
        fail(what + ": SIGTERM: the daemon " +
             (code ? "exited " + std::to_string(*code)
                   : "did not exit in " + std::to_string(timeout.count() / 1000) + " s") +
             ", expected exit 0; log " + parts_->tower.log_path().string());
}

void SoakRun::daemon_fault(FaultKind kind, milliseconds hold) {
    daemon_expected_ = false;
    if (kind == FaultKind::DaemonTerm) {
        term_daemon("daemon_term", 30s);
    } else {
        parts_->tower.stop(SIGKILL, 10s, now_s(), std::string(fault_name(kind)));
    }
    wait(hold);
    parts_->tower.start(now_s());
    daemon_expected_ = true;
}

// SIGTERM during a broker outage, and a start with the broker down: the broker stopped
// (the gate held, as for broker_stop), `hold` for CamEvents to wait in the outbox, the
// daemon SIGTERMed (exit 0: the journal keeps what is owed) and started again while the
// broker is still down. Held until the new daemon saved an image (its file name is after
// its start): it captures without a broker from its first moment. Then the broker comes
// back; the reconciliation proves every CamEvent owed by either lifetime arrived.
void SoakRun::broker_down_restart_fault(milliseconds hold) {
    auto& p = *parts_;
    p.gate.hold();
    broker_down_ = true;
    p.broker.stop();
    wait(hold);
    daemon_expected_ = false;
    term_daemon("broker_down_restart", 30s);
    const UnixMs started = wall_ms();
    p.tower.start(now_s());
    daemon_expected_ = true;
    if (!wait_until([&] { return images_since(p.ledger.ids(), started) > 0; }, kNoticeTimeout))
        fail(
            "broker_down_restart: the daemon started with the broker down saved no image "
            "within 30 s; log " +
            p.tower.log_path().string());
    const std::string seen = "SIGTERM in the outage: exit 0; started with the broker down, " +
                             std::to_string(images_since(p.ledger.ids(), started)) +
                             " image(s) saved before the broker came back";
    broker_back();
    aftermath_ = [this, seen] { faults_.back().evidence = seen; };
}

// SIGTERM while homing waits: an `init` Command, then, once a Status shows the sequence
// waiting for the axis ([homing] wait_s = kHomingWaitS), SIGTERM. The daemon must exit 0
// at once (not after the wait) with "homing: cancelled" in its log; started again after
// `hold`, it captures normally (the recovery).
void SoakRun::term_homing_fault(milliseconds hold) {
    auto& p = *parts_;
    const std::size_t cancelled_before = homings_cancelled(fg::test::read_file(p.tower.log_path()));
    await_status(shows_homing_wait);
    try {
        p.subscriber.publish("Command", "{\"cmd\":\"init\",\"id\":\"fg-soak-home\",\"ts\":" +
                                            std::to_string(wall_ms()) + "}");
    } catch (const std::exception& e) {
        fail(std::string("term_homing: cannot send the init Command: ") + e.what());
    }
    expect_awaited(
        "term_homing: no Status with homing.active and homing.wait_until set within 30 s of "
        "the init Command");
    const auto sent = std::chrono::steady_clock::now();
    daemon_expected_ = false;
    term_daemon("term_homing", 10s);
    const double exit_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    const bool cancelled =
        homings_cancelled(fg::test::read_file(p.tower.log_path())) > cancelled_before;
    if (!cancelled)
        fail(
            "term_homing: the daemon's log does not show \"homing: cancelled\" after the "
            "SIGTERM; log " +
            p.tower.log_path().string());
    wait(hold);
    p.tower.start(now_s());
    daemon_expected_ = true;
    const std::string seen = "SIGTERM in the homing wait: exit after " +
                             std::to_string(static_cast<int>(exit_s * 1000)) + " ms" +
                             (cancelled ? ", \"homing: cancelled\" logged" : "");
    aftermath_ = [this, seen] { faults_.back().evidence = seen; };
}

}  // namespace fg::soak
